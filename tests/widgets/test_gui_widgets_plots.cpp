// SPDX-License-Identifier: GPL-3.0-or-later
// TorquePlot and ErrorPlot: live fill up to the playback time, joint selector, compare, log scale;
// every curve drawn with a pen Qt draws on its fast path, and widened by the export's resolution.
#include <QCheckBox>
#include <QComboBox>
#include <QSignalSpy>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>

#include "posturelab/control/time_optimal_scaling.hpp"
#include "widgets/curve_pen.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/phase_plane_plot.hpp"
#include "widgets/plot_export.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/view_palette.hpp"

using posturelab::widgets::ErrorPlot;
using posturelab::widgets::ErrorSeries;
using posturelab::widgets::JointSeries;
using posturelab::widgets::TorquePlot;

namespace {

/// The paper's run: 1601 samples 5 ms apart.
constexpr int kSamples = 1601;
constexpr double kDt = 0.005;

QVector<double> times() {
  QVector<double> t(kSamples);
  for (int k = 0; k < kSamples; ++k) t[k] = k * kDt;
  return t;
}

/// Samples with t_k ≤ t, counted directly.
int countUpTo(const QVector<double>& t, double limit) {
  int n = 0;
  for (double v : t) n += v <= limit ? 1 : 0;
  return n;
}

JointSeries series(int joints, double scale) {
  JointSeries s;
  s.t = times();
  for (int i = 0; i < joints; ++i) {
    QVector<double> v(kSamples);
    for (int k = 0; k < kSamples; ++k) v[k] = scale * std::sin(0.5 * s.t[k] + i);
    s.perJoint.push_back(v);
  }
  return s;
}

int visibleGraphs(QCustomPlot* plot) {
  int n = 0;
  for (int i = 0; i < plot->graphCount(); ++i) n += plot->graph(i)->visible() ? 1 : 0;
  return n;
}

ErrorSeries errors(posturelab::ControllerType controller, double scale) {
  ErrorSeries e;
  e.controller = controller;
  e.t = times();
  for (double t : e.t) {
    e.postureError << scale * t * t;  // 0 at t = 0: a gap on a log axis
    e.tipError << 0.1 * scale * t;
  }
  return e;
}

/// The curves of `plot` (graphs of more than two samples: not the limit lines) whose pen Qt
/// strokes and fills instead of drawing as lines: a width other than 1 device pixel.
QStringList slowCurves(QCustomPlot* plot) {
  QStringList slow;
  for (int i = 0; i < plot->graphCount(); ++i) {
    const QCPGraph* graph = plot->graph(i);
    if (graph->dataCount() > 2 && !posturelab::widgets::isFastCurvePen(graph->pen()))
      slow << QStringLiteral("%1 (width %2, cosmetic %3)").arg(graph->name()).arg(graph->pen().widthF()).arg(graph->pen().isCosmetic());
  }
  return slow;
}

/// How much of `colour` column x of `image` holds, in pixels: each pixel tinted towards it
/// (the grey grid is not) counts by its coverage, |pixel − paper| / |colour − paper|, so a
/// 1-px line antialiased over two rows counts 1. The paper is the column's top pixel.
double inkOfColourInColumn(const QImage& image, int x, const QColor& colour) {
  auto distance = [](const QColor& a, const QColor& b) {
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
  };
  auto tint = [](const QColor& c) { return c.green() - std::max(c.red(), c.blue()); };  // the curve is green
  const QColor paper = image.pixelColor(x, 0);
  double ink = 0.0;
  for (int y = 0; y < image.height(); ++y) {
    const QColor c = image.pixelColor(x, y);
    if (tint(c) > 15) ink += std::min(1.0, static_cast<double>(distance(c, paper)) / distance(colour, paper));
  }
  return ink;
}

}  // namespace

class TestGuiWidgetsPlots : public QObject {
  Q_OBJECT

 private slots:
  void torqueLiveFillFollowsPlayback() {
    TorquePlot plot;
    plot.setFixedSize(640, 360);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    const JointSeries ff = series(3, 0.1), tau = series(3, 0.12);
    plot.setTorques(ff, tau);
    QCOMPARE(plot.jointCount(), 3);
    QCOMPARE(plot.shownSampleCount(), kSamples);  // no playback time yet: everything
    for (double t : {2.0, 0.7, 5.123, 0.0, -1.0, 8.0, 3.3}) {
      plot.setPlaybackTime(t);
      const int expected = countUpTo(ff.t, t);
      QCOMPARE(plot.shownSampleCount(), expected);
      for (int i = 0; i < plot.plot()->graphCount(); ++i) {
        QCPGraph* g = plot.plot()->graph(i);
        QCOMPARE(g->dataCount(), expected);
        if (expected > 0) QCOMPARE(g->data()->at(expected - 1)->key, ff.t[expected - 1]);
      }
    }
    // the shown samples are the series' own values: τ of joint 2 at the last shown sample
    plot.setPlaybackTime(1.0);
    const int n = countUpTo(tau.t, 1.0);
    QCPGraph* tau2 = plot.plot()->graph(3);  // graphs: ff1, τ1, ff2, τ2, …
    QCOMPARE(tau2->data()->at(n - 1)->value, tau.perJoint[1][n - 1]);
  }

  void torqueJointSelector() {
    TorquePlot plot;
    plot.setFixedSize(640, 360);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.setTorques(series(4, 0.1), series(4, 0.1));
    QCOMPARE(plot.jointSelector()->count(), 5);  // all + 4 joints
    QCOMPARE(visibleGraphs(plot.plot()), 8);
    QSignalSpy selected(&plot, &TorquePlot::jointSelected);
    plot.jointSelector()->setFocus();
    QTest::keyClick(plot.jointSelector(), Qt::Key_Down);  // "joint 1"
    QTest::keyClick(plot.jointSelector(), Qt::Key_Down);  // "joint 2"
    QCOMPARE(selected.count(), 2);
    QCOMPARE(selected.last().at(0).toInt(), 1);
    QCOMPARE(plot.selectedJoint(), 1);
    QCOMPARE(visibleGraphs(plot.plot()), 2);  // τ_ff and τ of joint 2
    QVERIFY(plot.plot()->graph(2)->visible() && plot.plot()->graph(3)->visible());
    QCOMPARE(plot.plot()->graph(2)->pen().style(), Qt::DashLine);  // τ_ff dashed
    QCOMPARE(plot.plot()->graph(3)->pen().style(), Qt::SolidLine);
    // new data with fewer joints keeps a valid selection
    plot.setTorques(series(1, 0.1), series(1, 0.1));
    QCOMPARE(plot.selectedJoint(), -1);
    QCOMPARE(visibleGraphs(plot.plot()), 2);
  }

  void errorCompareAndLogScale() {
    ErrorPlot plot;
    plot.setFixedSize(640, 480);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    using posturelab::ControllerType;
    plot.setRuns({errors(ControllerType::Feedforward, 1e-4), errors(ControllerType::Pd, 1e-2),
                  errors(ControllerType::OpenLoop, 1.0), errors(ControllerType::ComputedTorque, 1e-5)});
    QCOMPARE(plot.runCount(), 4);
    QCOMPARE(plot.visibleCurveCount(), 1);  // compare off: the scene's controller only
    QSignalSpy compare(&plot, &ErrorPlot::compareToggled);
    QTest::mouseClick(plot.compareBox(), Qt::LeftButton);
    QCOMPARE(compare.count(), 1);
    QCOMPARE(compare.at(0).at(0).toBool(), true);
    QCOMPARE(plot.visibleCurveCount(), 4);

    plot.setPlaybackTime(4.0);
    QCOMPARE(plot.shownSampleCount(), countUpTo(times(), 4.0));

    QSignalSpy log(&plot, &ErrorPlot::logScaleToggled);
    QCPAxis* y = plot.plot()->axisRect(0)->axis(QCPAxis::atLeft);
    QCOMPARE(y->scaleType(), QCPAxis::stLinear);
    QCPGraph* first = plot.plot()->graph(0);
    QCOMPARE_EQ(first->data()->at(0)->value, 0.0);
    QTest::mouseClick(plot.logScaleBox(), Qt::LeftButton);
    QCOMPARE(log.count(), 1);
    QVERIFY(plot.logScale());
    QCOMPARE(y->scaleType(), QCPAxis::stLogarithmic);
    QVERIFY(!y->ticker().dynamicCast<QCPAxisTickerLog>().isNull());
    QVERIFY(std::isnan(first->data()->at(0)->value));  // error 0 is a gap on a log axis
    QCOMPARE(plot.shownSampleCount(), countUpTo(times(), 4.0));  // the playback time is kept
    QVERIFY(y->range().lower > 0.0);
    QTest::mouseClick(plot.logScaleBox(), Qt::LeftButton);
    QCOMPARE(y->scaleType(), QCPAxis::stLinear);
    QCOMPARE_EQ(first->data()->at(0)->value, 0.0);
  }

  // Pens wider than one device pixel go through Qt's stroker and a polygon fill: for the paper
  // run's 20 torque curves 23.9 ms a replot instead of 2.7 ms (BM_TorquePlotReplot), and up to
  // 2 s of GUI thread in the monkey (seed 1). Every curve of every view, every mode.
  void everyCurveIsDrawnWithAOneDevicePixelPen() {
    TorquePlot torques;
    torques.resize(900, 300);
    torques.show();
    QVERIFY(QTest::qWaitForWindowExposed(&torques));
    torques.setTorques(series(10, 0.1), series(10, 0.12));
    QCOMPARE(slowCurves(torques.plot()), QStringList());  // all joints
    // one joint, chosen as a user does: the selector, by keyboard
    QComboBox* selector = torques.jointSelector();
    selector->setFocus();
    QTest::keyClick(selector, Qt::Key_Down);
    QVERIFY(torques.selectedJoint() >= 0);
    QCOMPARE(visibleGraphs(torques.plot()), 2);
    QCOMPARE(slowCurves(torques.plot()), QStringList());

    ErrorPlot errorPlot;
    errorPlot.setRuns({errors(posturelab::ControllerType::Feedforward, 1.0), errors(posturelab::ControllerType::Pd, 2.0),
                       errors(posturelab::ControllerType::OpenLoop, 3.0)});
    errorPlot.setCompare(true);
    QCOMPARE(slowCurves(errorPlot.plot()), QStringList());

    posturelab::PhasePlane plane;
    for (int k = 0; k <= 400; ++k) {
      plane.z.push_back(k / 400.0);
      plane.profile.push_back(1.0);
      plane.controllable.push_back(1.5);
      plane.maximumVelocity.push_back(2.0);
    }
    posturelab::widgets::PhasePlanePlot phase;
    phase.setPhasePlane(plane, 2.0);
    QCOMPARE(slowCurves(phase.plot()), QStringList());
  }

  // The on-screen 1-px cosmetic pens must not become hairlines in a 288-dpi PNG: the export
  // draws them 1 logical px wide, 3 image px at 3× — as wide, in logical px, as at 96 dpi.
  void aPngExportWidensTheCurvesWithItsResolution() {
    ErrorSeries flat;
    flat.controller = posturelab::ControllerType::Feedforward;
    flat.t = times();
    flat.postureError.fill(0.5, kSamples);
    flat.tipError.fill(0.5, kSamples);
    // the axes from 0 to 1: the flat part in the middle of each panel
    flat.postureError.front() = flat.tipError.front() = 0.0;
    flat.postureError.back() = flat.tipError.back() = 1.0;
    ErrorPlot plot;
    plot.setRuns({flat});
    plot.resetView();
    const QColor colour = posturelab::widgets::controllerColor(posturelab::ControllerType::Feedforward);
    posturelab::widgets::PlotExportOptions options;
    options.width = 400;
    options.height = 300;
    double ink[2] = {0.0, 0.0};
    const double dpis[2] = {96.0, 288.0};
    for (int k = 0; k < 2; ++k) {
      options.dotsPerInch = dpis[k];
      auto png = posturelab::widgets::renderPlot(*plot.plot(), posturelab::widgets::PlotFormat::Png, options);
      QVERIFY2(png.ok(), png.ok() ? "" : png.error().c_str());
      const QImage image = QImage::fromData(*png, "PNG");
      QCOMPARE(image.width(), static_cast<int>(options.width * dpis[k] / 96.0));
      ink[k] = inkOfColourInColumn(image, image.width() / 2, colour);
    }
    // two panels, a curve each, 1 px wide at 96 dpi and 3 px at 288
    QVERIFY2(ink[0] >= 1.5 && ink[0] <= 3.0, qPrintable(QStringLiteral("%1 px of curve at 96 dpi").arg(ink[0])));
    QVERIFY2(ink[1] >= 2.5 * ink[0],
             qPrintable(QStringLiteral("%1 px of curve at 288 dpi, %2 at 96 dpi").arg(ink[1]).arg(ink[0])));
    // and the plot keeps its on-screen pens
    QCOMPARE(slowCurves(plot.plot()), QStringList());
  }
};

QTEST_MAIN(TestGuiWidgetsPlots)
#include "test_gui_widgets_plots.moc"
