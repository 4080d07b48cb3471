// SPDX-License-Identifier: GPL-3.0-or-later
// "Plan path" in the workbench, driven like a user: the menu action and Ctrl+Shift+P then a
// click on a tip target in the workspace; the result is one undoable edit whose spline is
// collision-free; Ctrl+Z puts the old path back.

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/tools/path_planning_controller.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/world/world.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/path_checks.hpp"
#include "support/planning_scenes.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a plan or a simulation before failing [ms] (turns a hang into a failure).
constexpr int kWait = 30000;
/// Dense samples of the planned spline checked for collisions.
constexpr int kDenseSamples = 5000;

/// Number of densely sampled postures of the scene's own path that touch an obstacle or themselves.
int collisionsAlong(const Scene& scene) {
  return testing::collisionsAlong(scene, PosturePath(scene.path.waypoints, scene.path.interpolation), kDenseSamples);
}

using testing::blockedPaperScene;
using testing::tipOf;

}  // namespace

class TestGuiPlanPath : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_plan_path"));
  }
  void init() {
    window_ = testing::windowOnScene(blockedPaperScene(), QSize(1400, 900), kWait);
    QVERIFY(window_ != nullptr);
  }
  void cleanup() { window_.reset(); }

  void planToLastWaypointIsOneUndoableEdit() {
    const Scene before = window_->document()->scene();
    QUndoStack* undo = window_->document()->undoStack();
    const int commands = undo->count();
    window_->pathPlanning()->planToLastWaypointAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->pathPlanning()->isRunning(), kWait);
    QTRY_COMPARE_WITH_TIMEOUT(undo->count(), commands + 1, kWait);
    const Scene& planned = window_->document()->scene();
    QCOMPARE(planned.path.waypoints.front(), before.path.waypoints.front());
    QVERIFY((planned.path.waypoints.back() - before.path.waypoints.back()).norm() < 1e-12);
    QVERIFY(planned.path.waypoints != before.path.waypoints);
    QCOMPARE(collisionsAlong(planned), 0);
    // The direct posture-space segment from start to goal runs through the blocker.
    Scene direct = before;
    direct.path.waypoints = {before.path.waypoints.front(), before.path.waypoints.back()};
    direct.path.interpolation = PathInterpolation::Linear;
    QVERIFY(collisionsAlong(direct) > 0);
    QTRY_VERIFY_WITH_TIMEOUT(QApplication::activeModalWidget() == nullptr, kWait);
    // A slow plan showed the window-modal progress dialog; the main window takes the keys again.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY2(window_->document()->scene().path.waypoints == before.path.waypoints,
             qPrintable(QString("undo index %1 of %2, focus %3")
                            .arg(undo->index()).arg(undo->count())
                            .arg(QApplication::focusWidget() ? QApplication::focusWidget()->metaObject()->className() : "none")));
  }

  void clickATipTarget() {
    const Scene before = window_->document()->scene();
    const Eigen::Vector2d target = tipOf(before, before.path.waypoints.back());
    QTest::keyClick(window_.get(), Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(window_->pathPlanning()->planToTipAction()->isChecked());
    widgets::WorkspaceView* view = window_->workspaceView();
    const QPoint pixel = view->mapFromWorld(QPointF(target.x(), target.y())).toPoint();
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, pixel);
    QVERIFY(!window_->pathPlanning()->planToTipAction()->isChecked());
    QTRY_VERIFY_WITH_TIMEOUT(!window_->pathPlanning()->isRunning(), kWait);
    const Scene& planned = window_->document()->scene();
    QVERIFY(planned.path.waypoints != before.path.waypoints);
    // The click lands on a whole pixel: the planned tip is on the clicked point, within a pixel.
    const QPointF clicked = view->mapToWorld(QPointF(pixel));
    const Eigen::Vector2d reached = tipOf(planned, planned.path.waypoints.back());
    QVERIFY((reached - Eigen::Vector2d(clicked.x(), clicked.y())).norm() < 1e-9);
    QCOMPARE(collisionsAlong(planned), 0);
    // Obstacles were not touched by the pick click.
    QCOMPARE(planned.obstacles.size(), before.obstacles.size());
  }

  void failedPlanShowsItsWarning() {
    // A tip target far out of reach: the planner refuses it; the user is told why in a
    // warning box (closing the progress dialog must not count as Cancel) and in the status bar.
    QSignalSpy finished(window_->pathPlanning(), &PathPlanningController::planFinished);
    const Scene before = window_->document()->scene();
    QTest::keyClick(window_.get(), Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    widgets::WorkspaceView* view = window_->workspaceView();
    // A click at the view's corner lies farther than the arm's 0.8 m from its base.
    const QPoint corner(2, 2);
    const QPointF world = view->mapToWorld(QPointF(corner));
    QVERIFY((Eigen::Vector2d(world.x(), world.y()) - before.arm.base).norm() > before.linkLengths().sum());
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, corner);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->pathPlanning()->isRunning(), kWait);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWait);  // the pick prompt, then the plan
    QCOMPARE(finished.last().at(0).toBool(), false);
    const QString message = finished.last().at(1).toString();
    QVERIFY(!message.isEmpty());
    QMessageBox* warning = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((warning = visibleWarning()) != nullptr, kWait);
    QCOMPARE(warning->text(), message);
    QVERIFY(window_->document()->scene() == before);
    warning->close();
  }

  void escapeLeavesPickMode() {
    QAction* pick = window_->pathPlanning()->planToTipAction();
    pick->setChecked(true);
    QTest::keyClick(window_->workspaceView(), Qt::Key_Escape);
    QVERIFY(!pick->isChecked());
  }

 private:
  QMessageBox* visibleWarning() const {
    for (QMessageBox* box : window_->findChildren<QMessageBox*>())
      if (box->isVisible() && box->icon() == QMessageBox::Warning) return box;
    return nullptr;
  }

  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiPlanPath)
#include "test_gui_plan_path.moc"
