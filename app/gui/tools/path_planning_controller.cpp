// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/path_planning_controller.hpp"

#include <QAction>
#include <QKeyEvent>
#include <QMessageBox>
#include <QMouseEvent>

#include "app/gui/document/replace_path_command.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/runners/job_progress_dialog.hpp"
#include "app/gui/tool_icons.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

PathPlanningController::PathPlanningController(SceneDocument* document,
                                               widgets::WorkspaceView* workspace,
                                               QWidget* dialogParent)
    : QObject(dialogParent), document_(document), workspace_(workspace), dialogParent_(dialogParent) {
  toLastWaypoint_ = new QAction(tr("Plan path to the &last waypoint"), this);
  toLastWaypoint_->setObjectName("planToLastWaypointAction");
  toLastWaypoint_->setShortcut(QKeySequence(tr("Ctrl+P")));
  toLastWaypoint_->setStatusTip(
      tr("Replace the path by a collision-free one from the first to the last waypoint"));
  connect(toLastWaypoint_, &QAction::triggered, this, [this] {
    const auto& waypoints = document_->scene().path.waypoints;
    if (!waypoints.empty()) plan(waypoints.back());
  });

  toTip_ = new QAction(toolIcon(ToolIcon::PlanToTip), tr("Plan path to a &tip…"), this);
  toTip_->setObjectName("planToTipAction");
  toTip_->setCheckable(true);
  toTip_->setShortcut(QKeySequence(tr("Ctrl+Shift+P")));
  toTip_->setStatusTip(tr("Click a tip target in the workspace: the planner picks the posture "
                          "(α0 and branch) that reaches it without collision"));
  connect(toTip_, &QAction::toggled, this, &PathPlanningController::setPickMode);
}

PathPlanningController::~PathPlanningController() = default;

void PathPlanningController::setPickMode(bool on) {
  if (on) {
    workspace_->installEventFilter(this);
    workspace_->setCursor(Qt::CrossCursor);
    emit planFinished(false, tr("Click the tip target in the workspace (Escape cancels)"));
  } else {
    workspace_->removeEventFilter(this);
    workspace_->unsetCursor();
  }
}

bool PathPlanningController::eventFilter(QObject* watched, QEvent* event) {
  if (watched != workspace_) return QObject::eventFilter(watched, event);
  if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    toTip_->setChecked(false);
    return true;
  }
  if (event->type() == QEvent::MouseButtonPress) {
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (mouse->button() != Qt::LeftButton) return false;
    const QPointF tip = workspace_->mapToWorld(mouse->position());
    toTip_->setChecked(false);
    plan(Eigen::Vector2d(tip.x(), tip.y()));
    return true;
  }
  // The press was taken: keep the view from starting a drag on the matching move/release.
  return event->type() == QEvent::MouseButtonRelease || event->type() == QEvent::MouseButtonDblClick;
}

bool PathPlanningController::plan(const PlanGoal& goal) {
  const Scene& scene = document_->scene();
  if (job_.isBusy() || scene.path.waypoints.size() < 2) return false;
  PlanRequest request = settings_;
  request.start = scene.path.waypoints.front();
  request.goal = goal;

  progress_ = std::make_unique<JobProgressDialog>(dialogParent_, tr("Plan path"),
                                                  tr("Planning a collision-free posture path…"), Qt::WindowModal);
  connect(progress_.get(), &JobProgressDialog::cancelRequested, this, [this] { job_.cancel(); });
  connect(&job_, &DebouncedJob::progress, progress_.get(), &JobProgressDialog::setProgress);
  job_.request([this, scene, request](const JobContext& context) mutable -> std::function<void()> {
    request.control = context.control;
    auto result = std::make_shared<Result<PlanResult>>(planPosturePath(scene, request));
    return [this, result, cancelled = context.control.cancelled()] { finish(*result, cancelled); };
  });
  return true;
}

void PathPlanningController::finish(const Result<PlanResult>& result, bool cancelled) {
  // Closed now (without counting as Cancel), so input reaches the main window again at once.
  progress_.reset();
  if (!result.ok()) {
    const QString message = QString::fromStdString(result.error());
    if (!cancelled) {
      auto* box = new QMessageBox(QMessageBox::Warning, tr("Plan path"), message, QMessageBox::Ok,
                                  dialogParent_);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    }
    emit planFinished(false, message);
    return;
  }
  const PlanResult& plan = result.value();
  document_->undoStack()->push(new ReplacePathCommand(document_, plan.waypoints, plan.interpolation,
                                                      tr("Plan path")));
  emit planFinished(true, tr("Planned %1 waypoints in %2 ms (min clearance %3 m)")
                              .arg(plan.waypoints.size())
                              .arg(1e3 * plan.planSeconds, 0, 'f', 1)
                              .arg(plan.minClearance, 0, 'f', 4));
}

}  // namespace posturelab::gui
