// SPDX-License-Identifier: GPL-3.0-or-later
// PostureSpaceView: dragging a waypoint marker, double-click insert and Delete emit intents.
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>

#include "widgets/posture_space_view.hpp"

using posturelab::Posture;
using posturelab::widgets::PostureSpaceView;

namespace {

/// Events land on whole pixels; one pixel in posture coordinates is below this [rad] here.
constexpr double kPixelTolerance = 0.02;

QPoint at(const PostureSpaceView& v, const Posture& p, PostureSpaceView::Panel panel) {
  return v.pixelOf(p, panel).toPoint();
}

void dragTo(QWidget* w, QPoint to) {
  QMouseEvent move(QEvent::MouseMove, QPointF(to), w->mapToGlobal(QPointF(to)), Qt::NoButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(w, &move);
}

}  // namespace

class TestGuiWidgetsPostureSpace : public QObject {
  Q_OBJECT

 private:
  PostureSpaceView* view_ = nullptr;
  std::vector<Posture> waypoints_{Posture(0.0, 0.0, 0.0), Posture(0.6, -0.3, 0.5), Posture(0.8, -0.5, 0.9)};

 private slots:
  void init() {
    view_ = new PostureSpaceView;
    view_->setFixedSize(720, 720);
    view_->setWaypoints(waypoints_);
    // a piecewise-linear path through the waypoints, 50 samples a segment
    std::vector<Posture> path;
    for (std::size_t k = 0; k + 1 < waypoints_.size(); ++k)
      for (int i = 0; i < 50; ++i) path.push_back(waypoints_[k] + (waypoints_[k + 1] - waypoints_[k]) * (i / 50.0));
    path.push_back(waypoints_.back());
    view_->setPath(path);
    view_->resetView();
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_));
    view_->plot()->replot();
  }
  void cleanup() { delete view_; }

  void dragWaypointInA1A2Panel() {
    QSignalSpy selected(view_, &PostureSpaceView::waypointSelected);
    QSignalSpy dragged(view_, &PostureSpaceView::waypointDragged);
    QWidget* plot = view_->plot();
    const QPoint start = at(*view_, waypoints_[1], PostureSpaceView::kPanelA1A2);
    const Posture target(0.7, -0.1, 0.5);
    const QPoint end = at(*view_, target, PostureSpaceView::kPanelA1A2);
    QTest::mousePress(plot, Qt::LeftButton, {}, start);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), 1);
    dragTo(plot, end);
    QTest::mouseRelease(plot, Qt::LeftButton, {}, end);
    QCOMPARE(dragged.count(), 2);
    QCOMPARE(dragged.last().at(0).toInt(), 1);
    QCOMPARE(dragged.last().at(3).toBool(), true);
    QCOMPARE(dragged.first().at(3).toBool(), false);
    QCOMPARE(dragged.first().at(4).toInt(), dragged.last().at(4).toInt());
    const auto before = qvariant_cast<Posture>(dragged.last().at(1));
    const auto after = qvariant_cast<Posture>(dragged.last().at(2));
    QCOMPARE(before, waypoints_[1]);
    QVERIFY2((after.head<2>() - target.head<2>()).norm() < kPixelTolerance,
             qPrintable(QStringLiteral("%1 %2").arg(after[0]).arg(after[1])));
    QCOMPARE(after[2], 0.5);  // α0 is not shown in this panel: unchanged
  }

  void dragWaypointInAlpha0Panel() {
    QSignalSpy dragged(view_, &PostureSpaceView::waypointDragged);
    QWidget* plot = view_->plot();
    const QPoint start = at(*view_, waypoints_[2], PostureSpaceView::kPanelA1Alpha0);
    const Posture target(0.8, -0.5, 0.7);
    const QPoint end = at(*view_, target, PostureSpaceView::kPanelA1Alpha0);
    QTest::mousePress(plot, Qt::LeftButton, {}, start);
    dragTo(plot, end);
    QTest::mouseRelease(plot, Qt::LeftButton, {}, end);
    QVERIFY(!dragged.isEmpty());
    const auto after = qvariant_cast<Posture>(dragged.last().at(2));
    QCOMPARE(dragged.last().at(0).toInt(), 2);
    QVERIFY(std::abs(after[2] - 0.7) < kPixelTolerance);
    QVERIFY(std::abs(after[0] - 0.8) < kPixelTolerance);
    QCOMPARE(after[1], -0.5);  // a2 is not shown in this panel: unchanged
  }

  void doubleClickInsertsOnTheRightSegment() {
    QSignalSpy insert(view_, &PostureSpaceView::waypointInsertRequested);
    // the midpoint of the second segment, projected on a1–a2
    const Posture mid = 0.5 * (waypoints_[1] + waypoints_[2]);
    QTest::mouseDClick(view_->plot(), Qt::LeftButton, {}, at(*view_, mid, PostureSpaceView::kPanelA1A2));
    QCOMPARE(insert.count(), 1);
    QCOMPARE(insert.at(0).at(0).toInt(), 2);
    const auto p = qvariant_cast<Posture>(insert.at(0).at(1));
    QVERIFY((p.head<2>() - mid.head<2>()).norm() < kPixelTolerance);
    // α0 from the nearest path sample (samples 0.008 rad apart in α0 on this segment)
    QVERIFY2(std::abs(p[2] - mid[2]) < kPixelTolerance, qPrintable(QString::number(p[2])));
  }

  void deleteRemovesSelected() {
    QSignalSpy remove(view_, &PostureSpaceView::waypointRemoveRequested);
    QTest::keyClick(view_->plot(), Qt::Key_Delete);
    QCOMPARE(remove.count(), 0);
    QTest::mouseClick(view_->plot(), Qt::LeftButton, {}, at(*view_, waypoints_[0], PostureSpaceView::kPanelAlpha0A2));
    QCOMPARE(view_->selectedWaypoint(), 0);
    QTest::keyClick(view_->plot(), Qt::Key_Delete);
    QCOMPARE(remove.count(), 1);
    QCOMPARE(remove.at(0).at(0).toInt(), 0);
  }

  void axesAreLinked() {
    QCustomPlot* plot = view_->plot();
    QCPAxisRect* top = plot->axisRect(0);  // the a1–a2 panel is the first in the layout
    top->axis(QCPAxis::atBottom)->setRange(-2.0, 3.0);
    top->axis(QCPAxis::atLeft)->setRange(-1.5, 0.5);
    plot->replot();
    // a1 lines up between a1–a2 and a1–α0, a2 between a1–a2 and α0–a2, at both ends of the ranges
    for (const Posture& p : {Posture(-2.0, -1.5, 0.3), Posture(3.0, 0.5, 0.3)}) {
      QCOMPARE(view_->pixelOf(p, PostureSpaceView::kPanelA1A2).x(),
               view_->pixelOf(p, PostureSpaceView::kPanelA1Alpha0).x());
      QCOMPARE(view_->pixelOf(p, PostureSpaceView::kPanelA1A2).y(),
               view_->pixelOf(p, PostureSpaceView::kPanelAlpha0A2).y());
    }
  }

  void obstacleMapAcceptsGrid() {
    posturelab::PostureSlice grid;
    grid.spec.a1Count = 4;
    grid.spec.a2Count = 3;
    grid.spec.a1Min = -1.0;
    grid.spec.a1Max = 1.0;
    grid.spec.a2Min = -1.0;
    grid.spec.a2Max = 1.0;
    grid.spec.alpha0 = 0.25;
    grid.cells.assign(12, posturelab::PostureCell::Free);
    grid.cells[5] = posturelab::PostureCell::ObstacleHit;
    grid.cells[6] = posturelab::PostureCell::SelfIntersecting;
    grid.cells[7] = posturelab::PostureCell::NotComputed;
    view_->setObstacleMap(grid);
    QCPColorMap* map = nullptr;
    for (int i = 0; i < view_->plot()->plottableCount(); ++i)
      if (auto* m = qobject_cast<QCPColorMap*>(view_->plot()->plottable(i))) map = m;
    QVERIFY(map);
    QVERIFY(map->visible());
    QCOMPARE(map->data()->keySize(), 4);
    QCOMPARE(map->data()->cell(1, 1), 1.0);  // cells[1·4 + 1]
    QCOMPARE(map->data()->cell(2, 1), 2.0);
    QVERIFY(std::isnan(map->data()->cell(0, 0)));  // free: transparent
    QVERIFY(std::isnan(map->data()->cell(3, 1)));  // not computed: transparent
    grid.spec.a1Count = 0;
    view_->setObstacleMap(grid);
    QVERIFY(!map->visible());
  }
};

QTEST_MAIN(TestGuiWidgetsPostureSpace)
#include "test_gui_widgets_posture_space.moc"
