// SPDX-License-Identifier: GPL-3.0-or-later
// The workspace painter's contact drawing: a contact with a normal force gets an arrow of
// force × scale along its normal, one without force only its dot; the legend names the scale;
// the banner covers the top of the view with its message.
#include <QtTest/QtTest>

#include <QImage>
#include <QPainter>

#include "widgets/view_palette.hpp"
#include "widgets/workspace_painter.hpp"

using namespace posturelab::widgets;

namespace {

QImage paint(const WorkspaceFrame& frame, const WorkspaceTransform& view) {
  QImage image(static_cast<int>(view.size.width()), static_cast<int>(view.size.height()), QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  paintWorkspace(painter, frame, view, QFont());
  return image;
}

/// Pixels of `image` close to `colour` in a 5 × 5 box around `at`.
int near(const QImage& image, const QPointF& at, const QColor& colour) {
  int count = 0;
  for (int dx = -2; dx <= 2; ++dx)
    for (int dy = -2; dy <= 2; ++dy) {
      const QColor c = image.pixelColor(static_cast<int>(at.x()) + dx, static_cast<int>(at.y()) + dy);
      count += std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) + std::abs(c.blue() - colour.blue()) < 60;
    }
  return count;
}

}  // namespace

class TestGuiWidgetsContactArrows : public QObject {
  Q_OBJECT

 private slots:
  void forceArrowAlongTheNormal() {
    WorkspaceTransform view;
    view.centre = QPointF(0.0, 0.0);
    view.pixelsPerMetre = 1000.0;
    view.size = QSizeF(400, 300);
    WorkspaceFrame frame;
    frame.contactArrowScale = 0.01;  // 10 N → 0.1 m = 100 px
    frame.contactPoints = {WorkspaceContact{QPointF(0.0, 0.0), QPointF(0.0, 1.0), 10.0}};
    const QColor arrow = viewPalette().contact.darker(150);
    const QImage withForce = paint(frame, view);
    const QPointF mid = view.toPixel(QPointF(0.0, 0.05));  // half way along the arrow (up)
    QVERIFY(near(withForce, mid, arrow) > 0);
    QVERIFY(near(withForce, view.toPixel(QPointF(0.0, -0.05)), arrow) == 0);  // not downwards
    frame.contactPoints.front().force = 0.0;  // an overlap: the dot only
    const QImage overlap = paint(frame, view);
    QCOMPARE(near(overlap, mid, arrow), 0);
    QVERIFY(near(overlap, view.toPixel(QPointF(0.0, 0.0)), arrow) > 0);
  }

  void bannerCoversTheTop() {
    WorkspaceTransform view;
    view.size = QSizeF(400, 300);
    WorkspaceFrame frame;
    const QImage plain = paint(frame, view);
    frame.bannerText = QStringLiteral("PD diverged: diverged at step 74 (t = 0.37 s): joint 8 ran away");
    const QImage banner = paint(frame, view);
    QVERIFY(plain.pixelColor(200, 40) != banner.pixelColor(200, 40));
    QCOMPARE(plain.pixelColor(200, 280), banner.pixelColor(200, 280));
  }
};

QTEST_MAIN(TestGuiWidgetsContactArrows)
#include "test_gui_widgets_contact_arrows.moc"
