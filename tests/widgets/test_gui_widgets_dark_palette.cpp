// SPDX-License-Identifier: GPL-3.0-or-later
// Dark mode: every view and plot takes its colours from the palette. Switching the widgets'
// palette to darkPalette() turns the workspace, the posture space, both plots and the
// transport icons dark and keeps their text light (pixels of grab()), and switching back
// restores the light look: the views react to QEvent::PaletteChange, not only at construction.
#include <QApplication>
#include <QHash>
#include <QImage>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>

#include "posturelab/core/posture.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/transport_bar.hpp"
#include "widgets/view_palette.hpp"
#include "widgets/workspace_view.hpp"

using namespace posturelab;
using namespace posturelab::widgets;

namespace {

/// Lightness (HSL, 0–255) above which a pixel on a dark background counts as legible text.
constexpr int kLightInk = 150;
/// Lightness below which a background counts as dark, and above which as light.
constexpr int kDarkBackground = 70;
constexpr int kLightBackground = 200;
/// Pixels of light ink a view with tick labels must show at least.
constexpr int kMinInkPixels = 40;

/// The most frequent colour of an image: its background.
QColor dominantColour(const QImage& image) {
  QHash<QRgb, int> counts;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ++counts[image.pixel(x, y) | 0xff000000u];
  QRgb best = 0;
  int bestCount = -1;
  for (auto it = counts.cbegin(); it != counts.cend(); ++it)
    if (it.value() > bestCount) {
      bestCount = it.value();
      best = it.key();
    }
  return QColor::fromRgb(best);
}

/// Pixels at least kLightInk light.
int lightPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += QColor::fromRgb(image.pixel(x, y)).lightness() >= kLightInk;
  return n;
}

QImage grabOf(QWidget& widget) {
  QApplication::processEvents();
  return widget.grab().toImage();
}

QVector<double> times() {
  QVector<double> t;
  for (int k = 0; k <= 100; ++k) t << 0.08 * k;
  return t;
}

}  // namespace

class TestGuiWidgetsDarkPalette : public QObject {
  Q_OBJECT

 private slots:
  void darkPaletteIsDark() {
    QVERIFY(isDarkPalette(darkPalette()));
    const ViewPalette dark = viewPaletteFor(darkPalette());
    QVERIFY(dark.dark);
    QVERIFY(dark.background.lightness() < kDarkBackground);
    QVERIFY(dark.text.lightness() >= kLightInk);
    // the light scheme keeps a light background and dark text
    QPalette light;
    light.setColor(QPalette::Base, Qt::white);
    light.setColor(QPalette::Text, Qt::black);
    const ViewPalette bright = viewPaletteFor(light);
    QVERIFY(!bright.dark);
    QVERIFY(bright.background.lightness() > kLightBackground);
    QVERIFY(bright.text.lightness() < kDarkBackground);
  }

  void workspaceFollowsThePalette() {
    WorkspaceView view;
    view.resize(500, 400);
    QVector<QPointF> arm;
    for (int i = 0; i <= 10; ++i) arm << QPointF(0.08 * i, 0.0);
    view.setActualArm(arm);
    view.setView(QPointF(0.4, 0.0), 500.0);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QColor lightBackground = dominantColour(grabOf(view));
    QVERIFY2(lightBackground.lightness() > kLightBackground, qPrintable(lightBackground.name()));

    view.setPalette(darkPalette());
    const QImage dark = grabOf(view);
    const QColor darkBackground = dominantColour(dark);
    QCOMPARE(darkBackground, viewPaletteFor(darkPalette()).background);
    QVERIFY(view.frame().colours.dark);
    // the tick labels are light on the dark background
    QVERIFY(lightPixels(dark.copy(0, dark.height() - 20, dark.width(), 20)) >= kMinInkPixels);

    view.setPalette(QPalette());
    QCOMPARE(dominantColour(grabOf(view)), lightBackground);
  }

  void postureSpaceFollowsThePalette() {
    PostureSpaceView view;
    view.resize(520, 520);
    view.setWaypoints({Posture(0.0, 0.0, 0.0), Posture(0.6, -0.3, 0.5)});
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(dominantColour(grabOf(view)).lightness() > kLightBackground);
    view.setPalette(darkPalette());
    const QImage dark = grabOf(view);
    QCOMPARE(dominantColour(dark), viewPaletteFor(darkPalette()).background);
    QVERIFY(lightPixels(dark) >= kMinInkPixels);
    // the axis tick labels take the palette's text colour
    const QCPAxis* a1 = view.plot()->axisRect(0)->axis(QCPAxis::atBottom);
    QCOMPARE(a1->tickLabelColor(), viewPaletteFor(darkPalette()).text);
  }

  void plotsFollowThePalette() {
    TorquePlot torques;
    JointSeries applied;
    applied.t = times();
    QVector<double> v;
    for (double t : applied.t) v << std::sin(t);
    applied.perJoint = {v, v};
    torques.setTorques(applied, applied);
    torques.resize(500, 300);
    ErrorPlot errors;
    ErrorSeries run;
    run.controller = ControllerType::Feedforward;
    run.t = times();
    for (double t : run.t) {
      run.postureError << 1e-3 * t;
      run.tipError << 1e-3 * t;
    }
    errors.setRuns({run});
    errors.resize(500, 300);
    for (QWidget* w : {static_cast<QWidget*>(&torques), static_cast<QWidget*>(&errors)}) {
      w->show();
      QVERIFY(QTest::qWaitForWindowExposed(w));
      QCustomPlot* plot = w->findChild<QCustomPlot*>();
      QVERIFY(plot);
      QVERIFY(dominantColour(grabOf(*plot)).lightness() > kLightBackground);
      w->setPalette(darkPalette());
      plot->replot();
      const QImage dark = grabOf(*plot);
      QCOMPARE(dominantColour(dark), viewPaletteFor(darkPalette()).background);
      QVERIFY(lightPixels(dark) >= kMinInkPixels);
      QCOMPARE(plot->legend->textColor(), viewPaletteFor(darkPalette()).text);
    }
  }

  void transportIconsAreVisibleOnDark() {
    TransportBar bar;
    bar.setPalette(darkPalette());
    bar.resize(600, 40);
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    QApplication::processEvents();
    const QIcon icon = bar.playPauseAction()->icon();
    const QImage glyph = icon.pixmap(QSize(20, 20)).toImage();
    // the glyph is drawn in the palette's light button text, not the style's dark pixmap
    QVERIFY(lightPixels(glyph) >= 20);
    bar.setPalette(QPalette());
    QApplication::processEvents();
    QCOMPARE(lightPixels(bar.playPauseAction()->icon().pixmap(QSize(20, 20)).toImage()), 0);
  }
};

QTEST_MAIN(TestGuiWidgetsDarkPalette)
#include "test_gui_widgets_dark_palette.moc"
