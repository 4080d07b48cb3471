// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/path_planning_controller.hpp"

#include <QAction>
#include <QKeyEvent>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProgressDialog>
#include <QThread>

#include "app/gui/document/replace_path_command.hpp"
#include "app/gui/document/scene_document.hpp"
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

PathPlanningController::~PathPlanningController() {
  if (thread_ != nullptr) {
    cancel_ = true;
    thread_->wait();
  }
}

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
  if (thread_ != nullptr || scene.path.waypoints.size() < 2) return false;
  PlanRequest request = settings_;
  request.start = scene.path.waypoints.front();
  request.goal = goal;
  request.cancel = &cancel_;
  request.progress = [this](double fraction) {
    QMetaObject::invokeMethod(this, [this, fraction] {
      if (progress_ != nullptr) progress_->setValue(static_cast<int>(100.0 * fraction));
    }, Qt::QueuedConnection);
  };
  cancel_ = false;
  result_.reset();

  progress_ = new QProgressDialog(tr("Planning a collision-free posture path…"), tr("Cancel"), 0, 100,
                                  dialogParent_);
  progress_->setWindowTitle(tr("Plan path"));
  progress_->setWindowModality(Qt::WindowModal);
  progress_->setMinimumDuration(kProgressDelayMilliseconds);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  connect(progress_, &QProgressDialog::canceled, this, [this] { cancel_ = true; });

  thread_ = QThread::create([this, scene, request] { result_.emplace(planPosturePath(scene, request)); });
  connect(thread_, &QThread::finished, this, &PathPlanningController::onThreadFinished);
  thread_->start();
  return true;
}

void PathPlanningController::onThreadFinished() {
  thread_->wait();
  thread_->deleteLater();
  thread_ = nullptr;
  // Close the (window-modal) dialog now, so input reaches the main window again at once.
  // Closing a QProgressDialog emits canceled(): stop listening first, or every plan would end
  // as cancelled and a failed plan's warning would never show.
  progress_->disconnect(this);
  progress_->close();
  progress_->deleteLater();
  progress_ = nullptr;
  if (!result_ || !result_->ok()) {
    const QString message = result_ ? QString::fromStdString(result_->error()) : tr("plan: no result");
    if (!cancel_) {
      auto* box = new QMessageBox(QMessageBox::Warning, tr("Plan path"), message, QMessageBox::Ok,
                                  dialogParent_);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    }
    emit planFinished(false, message);
    return;
  }
  const PlanResult& plan = result_->value();
  document_->undoStack()->push(new ReplacePathCommand(document_, plan.waypoints, plan.interpolation,
                                                      tr("Plan path")));
  emit planFinished(true, tr("Planned %1 waypoints in %2 ms (min clearance %3 m)")
                              .arg(plan.waypoints.size())
                              .arg(1e3 * plan.planSeconds, 0, 'f', 1)
                              .arg(plan.minClearance, 0, 'f', 4));
}

}  // namespace posturelab::gui
