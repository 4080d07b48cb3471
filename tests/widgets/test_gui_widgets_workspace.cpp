// SPDX-License-Identifier: GPL-3.0-or-later
// WorkspaceView: real mouse and key events produce the right intents in world metres.
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <cmath>

#include "widgets/workspace_view.hpp"

using posturelab::BoxObstacle;
using posturelab::CircleObstacle;
using posturelab::Obstacle;
using posturelab::widgets::WorkspaceView;

namespace {

/// View scale used by every test [px/m].
constexpr double kPixelsPerMetre = 500.0;
/// Events land on whole pixels: a world point is off by up to one pixel [m] (with margin).
constexpr double kPixelTolerance = 1.5 / kPixelsPerMetre;

QPoint px(const WorkspaceView& w, QPointF world) { return w.mapFromWorld(world).toPoint(); }

/// A mouse move with buttons held (QTest::mouseMove carries no buttons in Qt 6).
void dragTo(QWidget& w, QPoint at, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent move(QEvent::MouseMove, QPointF(at), w.mapToGlobal(QPointF(at)), Qt::NoButton,
                   Qt::LeftButton, modifiers);
  QApplication::sendEvent(&w, &move);
}

Eigen::Vector2d circleCenter(const Obstacle& o) { return std::get<CircleObstacle>(o.shape).center; }

}  // namespace

class TestGuiWidgetsWorkspace : public QObject {
  Q_OBJECT

 private:
  WorkspaceView* view_ = nullptr;

  std::vector<Obstacle> obstacles() const {
    Obstacle circle{CircleObstacle{{0.3, 0.25}, 0.05}, "disc"};
    Obstacle box{BoxObstacle{{0.5, -0.2}, {0.1, 0.06}, 0.3}, ""};
    return {circle, box};
  }

 private slots:
  void init() {
    view_ = new WorkspaceView;
    view_->setFixedSize(640, 480);
    view_->setObstacles(obstacles());
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_));
    view_->setView(QPointF(0.4, 0.0), kPixelsPerMetre);
  }
  void cleanup() { delete view_; }

  void mapsRoundTrip() {
    const QPointF world(0.123, -0.456);
    const QPointF back = view_->mapToWorld(view_->mapFromWorld(world));
    QVERIFY(std::abs(back.x() - world.x()) < 1e-12 && std::abs(back.y() - world.y()) < 1e-12);
    // y up: a larger world y is higher on screen
    QVERIFY(view_->mapFromWorld({0.0, 0.1}).y() < view_->mapFromWorld({0.0, 0.0}).y());
    QCOMPARE(view_->mapFromWorld({0.4, 0.0}), QPointF(320.0, 240.0));
  }

  void dragObstacleEmitsFromTo() {
    QSignalSpy selected(view_, &WorkspaceView::obstacleSelected);
    QSignalSpy dragged(view_, &WorkspaceView::obstacleDragged);
    const QPoint start = px(*view_, {0.3, 0.25});
    const QPoint end = px(*view_, {0.4, 0.2});
    QTest::mousePress(view_, Qt::LeftButton, {}, start);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), 0);
    dragTo(*view_, (start + end) / 2);
    dragTo(*view_, end);
    QTest::mouseRelease(view_, Qt::LeftButton, {}, end);
    QCOMPARE(dragged.count(), 3);  // two moves and the release
    const int dragId = dragged.at(0).at(4).toInt();
    for (int i = 0; i < dragged.count(); ++i) {
      QCOMPARE(dragged.at(i).at(0).toInt(), 0);
      QCOMPARE(dragged.at(i).at(3).toBool(), i == dragged.count() - 1);
      QCOMPARE(dragged.at(i).at(4).toInt(), dragId);
      const auto before = qvariant_cast<Obstacle>(dragged.at(i).at(1));
      QCOMPARE(circleCenter(before), Eigen::Vector2d(0.3, 0.25));
    }
    const auto after = qvariant_cast<Obstacle>(dragged.last().at(2));
    const Eigen::Vector2d moved = circleCenter(after);
    QVERIFY2((moved - Eigen::Vector2d(0.4, 0.2)).norm() < kPixelTolerance,
             qPrintable(QStringLiteral("centre %1 %2").arg(moved.x()).arg(moved.y())));
    QCOMPARE(std::get<CircleObstacle>(after.shape).radius, 0.05);
    QCOMPARE(after.name, std::string("disc"));
    QCOMPARE(view_->selectedObstacle(), 0);

    // the next drag has a new id
    QTest::mousePress(view_, Qt::LeftButton, {}, start);
    dragTo(*view_, end);
    QTest::mouseRelease(view_, Qt::LeftButton, {}, end);
    QVERIFY(dragged.last().at(4).toInt() != dragId);
  }

  void circleHandleSetsRadius() {
    view_->setSelectedObstacle(0);
    QSignalSpy dragged(view_, &WorkspaceView::obstacleDragged);
    const QPoint handle = px(*view_, {0.35, 0.25});  // centre + (r, 0)
    const QPoint end = px(*view_, {0.3, 0.33});      // 0.08 m above the centre
    QTest::mousePress(view_, Qt::LeftButton, {}, handle);
    dragTo(*view_, end);
    QTest::mouseRelease(view_, Qt::LeftButton, {}, end);
    QVERIFY(!dragged.isEmpty());
    const auto after = qvariant_cast<Obstacle>(dragged.last().at(2));
    const auto& circle = std::get<CircleObstacle>(after.shape);
    QVERIFY(std::abs(circle.radius - 0.08) < kPixelTolerance);
    QCOMPARE(circle.center, Eigen::Vector2d(0.3, 0.25));
  }

  void boxRotateHandleTurnsBox() {
    view_->setSelectedObstacle(1);
    QSignalSpy dragged(view_, &WorkspaceView::obstacleDragged);
    // the rotation handle sits on the box's +y axis, 24 px beyond its top edge
    const double angle = 0.3;
    const Eigen::Vector2d up(-std::sin(angle), std::cos(angle));
    const Eigen::Vector2d top = Eigen::Vector2d(0.5, -0.2) + 0.03 * up;
    const QPointF handle = view_->mapFromWorld({top.x(), top.y()}) + 24.0 * QPointF(up.x(), -up.y());
    // drag it to straight left of the centre: the +y axis then points along −x, angle = π/2
    const QPoint end = px(*view_, {0.35, -0.2});
    QTest::mousePress(view_, Qt::LeftButton, {}, handle.toPoint());
    dragTo(*view_, end);
    QTest::mouseRelease(view_, Qt::LeftButton, {}, end);
    QVERIFY(!dragged.isEmpty());
    const auto box = std::get<BoxObstacle>(qvariant_cast<Obstacle>(dragged.last().at(2)).shape);
    QVERIFY2(std::abs(box.angle - M_PI / 2) < 0.01, qPrintable(QString::number(box.angle)));
    QCOMPARE(box.size, Eigen::Vector2d(0.1, 0.06));
  }

  void wheelZoomKeepsPointUnderCursor() {
    const QPointF cursor(150.0, 100.0);
    const QPointF before = view_->mapToWorld(cursor);
    const double scale = view_->pixelsPerMetre();
    QWheelEvent wheel(cursor, view_->mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view_, &wheel);
    const QPointF after = view_->mapToWorld(cursor);
    QVERIFY(std::abs(after.x() - before.x()) < 1e-12 && std::abs(after.y() - before.y()) < 1e-12);
    QVERIFY(std::abs(view_->pixelsPerMetre() / scale - 1.2 * 1.2) < 1e-12);  // two notches
  }

  void deleteAndDuplicateKeys() {
    QSignalSpy remove(view_, &WorkspaceView::deleteObstacleRequested);
    QSignalSpy duplicate(view_, &WorkspaceView::duplicateObstacleRequested);
    QTest::keyClick(view_, Qt::Key_Delete);
    QCOMPARE(remove.count(), 0);  // nothing selected
    QTest::mouseClick(view_, Qt::LeftButton, {}, px(*view_, {0.5, -0.2}));
    QCOMPARE(view_->selectedObstacle(), 1);
    QTest::keyClick(view_, Qt::Key_Delete);
    QCOMPARE(remove.count(), 1);
    QCOMPARE(remove.at(0).at(0).toInt(), 1);
    QTest::keyClick(view_, Qt::Key_D, Qt::ControlModifier);
    QCOMPARE(duplicate.count(), 1);
    QCOMPARE(duplicate.at(0).at(0).toInt(), 1);
    // a click on empty space deselects
    QSignalSpy selected(view_, &WorkspaceView::obstacleSelected);
    QTest::mouseClick(view_, Qt::LeftButton, {}, px(*view_, {0.0, -0.4}));
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), -1);
  }

  void waypointTipDragCarriesShift() {
    QVector<QPointF> joints;
    for (int i = 0; i <= 10; ++i) joints << QPointF(0.08 * i, 0.0);
    view_->setWaypointGhost(1, joints);
    QSignalSpy tip(view_, &WorkspaceView::waypointTipDragged);
    const QPoint start = px(*view_, {0.8, 0.0});
    const QPoint end = px(*view_, {0.6, 0.3});
    QTest::mousePress(view_, Qt::LeftButton, Qt::ShiftModifier, start);
    dragTo(*view_, end, Qt::ShiftModifier);
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::ShiftModifier, end);
    QCOMPARE(tip.count(), 2);
    QCOMPARE(tip.last().at(0).toInt(), 1);
    const QPointF target = tip.last().at(1).toPointF();
    QVERIFY(std::hypot(target.x() - 0.6, target.y() - 0.3) < kPixelTolerance);
    QCOMPARE(tip.last().at(2).toBool(), true);
    QCOMPARE(tip.last().at(3).toBool(), true);
    QCOMPARE(tip.first().at(3).toBool(), false);
    // without Shift: no swing; no obstacle signal either
    QSignalSpy dragged(view_, &WorkspaceView::obstacleDragged);
    QTest::mousePress(view_, Qt::LeftButton, {}, start);
    dragTo(*view_, end);
    QTest::mouseRelease(view_, Qt::LeftButton, {}, end);
    QCOMPARE(tip.last().at(2).toBool(), false);
    QCOMPARE(dragged.count(), 0);
  }

  void fitShowsEverything() {
    QVector<QPointF> joints;
    for (int i = 0; i <= 10; ++i) joints << QPointF(0.08 * i, 0.0);
    view_->setActualArm(joints);
    view_->fitToScene();
    const QRectF bounds = view_->sceneBounds();
    for (const QPointF corner : {bounds.topLeft(), bounds.bottomRight()}) {
      const QPointF p = view_->mapFromWorld(corner);
      QVERIFY(p.x() >= 0 && p.x() <= view_->width() && p.y() >= 0 && p.y() <= view_->height());
    }
    // the reach disc of radius ℓ = 0.8 m around the base is inside the bounds
    QVERIFY(bounds.contains(QRectF(-0.8, -0.8, 1.6, 1.6)));
  }
};

QTEST_MAIN(TestGuiWidgetsWorkspace)
#include "test_gui_widgets_workspace.moc"
