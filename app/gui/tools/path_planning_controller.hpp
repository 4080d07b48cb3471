// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// "Plan path" in the workbench: plans a collision-free posture path (engine/planning/posture_planner.hpp)
/// from the scene's first waypoint to the last waypoint, or to a tip target the user clicks in
/// the workspace, on a worker thread (the workbench's one job mechanism, DebouncedJob) with a
/// progress dialog that can cancel (JobProgressDialog: only the user's Cancel cancels, so a
/// failed plan's warning is shown); the result is one undoable edit (ReplacePathCommand).

#include <memory>

#include <QObject>
#include <QString>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/planning/posture_planner.hpp"
#include "posturelab/core/result.hpp"

class QAction;
class QWidget;

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

class JobProgressDialog;
class SceneDocument;

/// Owns the planning actions, the worker thread and the progress dialog.
class PathPlanningController : public QObject {
  Q_OBJECT
 public:
  PathPlanningController(SceneDocument* document, widgets::WorkspaceView* workspace,
                         QWidget* dialogParent);
  ~PathPlanningController() override;

  /// "Plan path to the last waypoint": the goal is that waypoint's posture.
  QAction* planToLastWaypointAction() const { return toLastWaypoint_; }
  /// "Plan path to a tip…" (checkable): the next left click in the workspace picks the tip
  /// target [m]; Escape leaves the pick mode.
  QAction* planToTipAction() const { return toTip_; }

  /// Starts planning from the first waypoint to `goal` with `request`'s other settings;
  /// false when a plan is already running or the scene has fewer than two waypoints.
  bool plan(const PlanGoal& goal);
  bool isRunning() const { return job_.isBusy(); }
  /// Asks the running plan to stop (its result is then "cancelled").
  void cancel() { job_.cancel(); }

  /// The settings every plan starts from (seed, time limit, clearance margin, planner).
  PlanRequest& settings() { return settings_; }

 signals:
  /// A plan ended: applied (ok) or not, with a one-line message for the status bar.
  void planFinished(bool ok, const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void setPickMode(bool on);
  /// On the GUI thread when the plan ended: `cancelled` when the user stopped it.
  void finish(const Result<PlanResult>& result, bool cancelled);

  SceneDocument* document_;
  widgets::WorkspaceView* workspace_;
  QWidget* dialogParent_;
  QAction* toLastWaypoint_ = nullptr;
  QAction* toTip_ = nullptr;
  std::unique_ptr<JobProgressDialog> progress_;
  PlanRequest settings_;
  /// Last: stopped (and its worker joined) before anything its deliveries use goes.
  DebouncedJob job_{0};
};

}  // namespace posturelab::gui
