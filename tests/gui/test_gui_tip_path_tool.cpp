// SPDX-License-Identifier: GPL-3.0-or-later
// "Draw tip path" in the workbench, driven like a user: Ctrl+T, clicks on three points through
// tight-passage's gap in the workspace view, the tracked path replaces the posture path as one
// undoable edit whose desired tip goes through the clicked points; dragging a drawn point
// recomputes (one more undo step for the whole drag); Ctrl+Z restores the old path. A path
// replaced by something else (a plan's edit, Ctrl+Z) takes the drawn polyline off the view.

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/gui/document/replace_path_command.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/tools/tip_path_tool.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/scene_files.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a tracking or a simulation before failing [ms] (turns a hang into a failure).
constexpr int kWait = 30000;

Scene tightPassage() {
  return testing::sceneFile("tight-passage.json");
}

Eigen::Vector2d tipOf(const Scene& scene, const Posture& lambda) {
  const PostureJacobian map(scene.linkLengths());
  return tipPosition(scene.linkLengths(), map.jointAngles(lambda), scene.arm.base);
}

}  // namespace

class TestGuiTipPathTool : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_tip_path_tool"));
  }
  void init() {
    window_ = testing::windowOnScene(tightPassage(), QSize(1400, 900), kWait);
    QVERIFY(window_ != nullptr);
  }
  void cleanup() { window_.reset(); }

  void clickPointsThroughTheGapThenDragAndUndo() {
    TipPathTool* tool = window_->tipPathTool();
    tool->settings().clearance = 0.003;
    const Scene before = window_->document()->scene();
    QUndoStack* undo = window_->document()->undoStack();
    const int commands = undo->count();
    widgets::WorkspaceView* view = window_->workspaceView();
    view->setView(QPointF(0.35, 0.0), 1500.0);  // 1 px = 0.67 mm

    QTest::keyClick(window_.get(), Qt::Key_T, Qt::ControlModifier);
    QVERIFY(tool->drawAction()->isChecked());
    const std::vector<QPointF> targets{{0.22, 0.0}, {0.36, 0.0}, {0.46, 0.0}};
    std::vector<QPoint> pixels;
    for (const QPointF& target : targets) {
      pixels.push_back(view->mapFromWorld(target).toPoint());
      QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, pixels.back());
    }
    QCOMPARE(tool->points().size(), targets.size());
    QCOMPARE(view->frame().drawnTipPath.size(), qsizetype(3));
    QTRY_VERIFY_WITH_TIMEOUT(!tool->isRunning() && undo->count() > commands, kWait);
    // Each click with ≥ 2 points starts a tracking; superseded ones are dropped, so the last
    // result (all three points) is on top. Clicks are whole pixels: compare with the clicked points.
    const Scene& tracked = window_->document()->scene();
    QVERIFY(tracked.path.waypoints != before.path.waypoints);
    const PosturePath path(tracked.path.waypoints, tracked.path.interpolation);
    QVERIFY((tipOf(tracked, path.eta(0.0)) - tool->points().front()).norm() < 1e-6);
    QVERIFY((tipOf(tracked, path.eta(1.0)) - tool->points().back()).norm() < 1e-6);
    QVERIFY(!view->frame().drawnTipPathFailed);
    const int afterClicks = undo->count();

    // Drag the last point 1 cm up (real press, moves, release): one more undo step.
    const QPoint from = pixels.back();
    const QPoint to = view->mapFromWorld(QPointF(0.46, 0.01)).toPoint();
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
    for (int step = 1; step <= 5; ++step) {
      QMouseEvent move(QEvent::MouseMove, QPointF(from + (to - from) * step / 5), view->mapToGlobal(QPointF(from + (to - from) * step / 5)),
                       Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(view, &move);
      QTest::qWait(20);
    }
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, to);
    // The moves' trackings may finish (and the tool stand idle for a moment) before the
    // release's own one starts: wait for the path that ends at the released point, then check
    // that the drag was one undo step and nothing runs.
    const QPointF released = view->mapToWorld(QPointF(to));
    auto endsAtRelease = [&] {
      const Scene& dragged = window_->document()->scene();
      const PosturePath draggedPath(dragged.path.waypoints, dragged.path.interpolation);
      return (tipOf(dragged, draggedPath.eta(1.0)) - Eigen::Vector2d(released.x(), released.y())).norm() < 1e-6;
    };
    QTRY_VERIFY_WITH_TIMEOUT(endsAtRelease() && !tool->isRunning(), kWait);
    QCOMPARE(undo->count(), afterClicks + 1);

    // POSTURELAB_SCREENSHOT_DIR=folder keeps a picture of the window with the run played to the end.
    if (const QString shots = qEnvironmentVariable("POSTURELAB_SCREENSHOT_DIR"); !shots.isEmpty()) {
      QVERIFY(window_->waitUntilIdle(kWait));
      view->setView(QPointF(0.33, 0.08), 1000.0);
      window_->showPlaybackEnd();
      QCoreApplication::processEvents();
      window_->grab().save(QDir(shots).filePath(QStringLiteral("draw-tip-path.png")));
    }

    // Escape leaves the tool, the drawn path stays; undo twice... back to the path before.
    QTest::keyClick(view, Qt::Key_Escape);
    QVERIFY(!tool->drawAction()->isChecked());
    QCOMPARE(view->frame().drawnTipPath.size(), qsizetype(3));
    while (undo->index() > commands) undo->undo();
    QVERIFY(window_->document()->scene().path.waypoints == before.path.waypoints);
  }

  void aPathReplacedOtherwiseTakesTheDrawnPathAway() {
    TipPathTool* tool = window_->tipPathTool();
    widgets::WorkspaceView* view = window_->workspaceView();
    QUndoStack* undo = window_->document()->undoStack();
    view->setView(QPointF(0.35, 0.0), 1500.0);
    QTest::keyClick(window_.get(), Qt::Key_T, Qt::ControlModifier);
    for (const QPointF target : {QPointF(0.22, 0.0), QPointF(0.36, 0.0)})
      QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->mapFromWorld(target).toPoint());
    const int commands = undo->count();
    QTRY_VERIFY_WITH_TIMEOUT(!tool->isRunning() && undo->count() == commands + 1, kWait);
    QCOMPARE(view->frame().drawnTipPath.size(), qsizetype(2));
    // The tracked path is on top: the drawn points stay while it is the scene's.
    QCoreApplication::processEvents();
    QCOMPARE(tool->points().size(), std::size_t{2});

    // A plan replaces the path (what PathPlanningController pushes): the drawn path goes.
    const std::vector<Posture> planned{window_->document()->scene().path.waypoints.front(), Posture(0.1, 0.0, 0.0)};
    undo->push(new ReplacePathCommand(window_->document(), planned, PathInterpolation::Linear, QStringLiteral("Plan path")));
    QVERIFY(tool->points().empty());
    QCOMPARE(view->frame().drawnTipPath.size(), qsizetype(0));

    // Ctrl+Z back to the tracked path does not bring it back (it was not drawn for that edit),
    // and drawing again starts from nothing.
    QTest::keyClick(view, Qt::Key_Escape);  // leave the tool
    // The tracking's progress dialog (shown when it lasted, e.g. under the sanitizers) may have
    // been the active window: the shortcut goes to the main window once it is active again.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    const int afterPlan = undo->index();
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), afterPlan - 1);
    QVERIFY(tool->points().empty());
  }

  void unreachablePointIsReportedAndChangesNothing() {
    TipPathTool* tool = window_->tipPathTool();
    const Scene before = window_->document()->scene();
    tool->setPoints({{0.3, 0.2}, {0.95, 0.0}});
    QTRY_VERIFY_WITH_TIMEOUT(!tool->isRunning(), kWait);
    QTRY_VERIFY_WITH_TIMEOUT(window_->workspaceView()->frame().drawnTipPathFailed, kWait);
    QVERIFY(window_->document()->scene().path.waypoints == before.path.waypoints);
  }

  void simplifiesAFreehandStroke() {
    // A straight stroke with 1 px jitter keeps only its ends; a corner is kept.
    std::vector<Eigen::Vector2d> stroke;
    for (int i = 0; i <= 100; ++i) stroke.push_back({i * 1.0, (i % 2) * 1.0});
    QCOMPARE(simplifyPolyline(stroke, 3.0).size(), std::size_t{2});
    for (int i = 1; i <= 100; ++i) stroke.push_back({100.0, i * 1.0});
    const auto corner = simplifyPolyline(stroke, 3.0);
    QCOMPARE(corner.size(), std::size_t{3});
  }

 private:
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiTipPathTool)
#include "test_gui_tip_path_tool.moc"
