// SPDX-License-Identifier: GPL-3.0-or-later
// "Plan path" in the workbench, driven like a user: the menu action and Ctrl+Shift+P then a
// click on a tip target in the workspace; the result is one undoable edit whose spline is
// collision-free; Ctrl+Z puts the old path back.

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/tools/path_planning_controller.hpp"
#include "engine/kinematics/forward_kinematics.hpp"
#include "engine/kinematics/posture_jacobian.hpp"
#include "engine/control/posture_path.hpp"
#include "engine/io/scene_json.hpp"
#include "engine/world/world.hpp"
#include "widgets/workspace_view.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a plan or a simulation before failing [ms] (turns a hang into a failure).
constexpr int kWait = 30000;
/// Dense samples of the planned spline checked for collisions.
constexpr int kDenseSamples = 5000;

/// The paper scene with a disc on the straight posture-space route from start to goal.
Scene blockedPaperScene() {
  auto loaded = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  if (!loaded) qFatal("%s", loaded.error().c_str());
  Scene scene = *loaded;
  const PostureJacobian map(scene.linkLengths());
  Eigen::Matrix2Xd joints;
  jointPositions(scene.linkLengths(), map.jointAngles(0.5 * scene.path.waypoints.back()), scene.arm.base,
                 joints);
  Obstacle blocker;
  blocker.shape = CircleObstacle{joints.col(joints.cols() - 1), 0.04};
  blocker.name = "blocker";
  scene.obstacles.push_back(blocker);
  return scene;
}

int collisionsAlong(const Scene& scene) {
  const auto world = World::fromScene(scene);
  if (!world) qFatal("%s", world.error().c_str());
  const PostureJacobian map(scene.linkLengths());
  WorldWorkspace ws(*world);
  const PosturePath path(scene.path.waypoints, scene.path.interpolation);
  int collisions = 0;
  for (int s = 0; s < kDenseSamples; ++s) {
    const WorldSummary summary = world->summarize(map, path.eta(s / double(kDenseSamples - 1)), ws);
    if (summary.obstacleHit || summary.selfContact) ++collisions;
  }
  return collisions;
}

Eigen::Vector2d tipOf(const Scene& scene, const Posture& lambda) {
  const PostureJacobian map(scene.linkLengths());
  return tipPosition(scene.linkLengths(), map.jointAngles(lambda), scene.arm.base);
}

}  // namespace

class TestGuiPlanPath : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("PostureLabTests");
    QCoreApplication::setApplicationName("test_gui_plan_path");
    QVERIFY(settingsDir_.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_.path());
  }
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->setScene(blockedPaperScene(), QString());
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->waitUntilIdle(kWait));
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

  QTemporaryDir settingsDir_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiPlanPath)
#include "test_gui_plan_path.moc"
