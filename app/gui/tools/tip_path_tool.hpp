// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// "Draw tip path" in the workbench: the user gives the tip a polyline in the workspace and
/// the arm finds the postures that follow it (engine/planning/tip_path_tracker.hpp).
///
/// With the tool on (checkable action, Ctrl+T):
/// - left click on empty space: append a point; left drag: draw freehand — the stroke is
///   simplified (Douglas–Peucker, kSimplifyPixels) and its points appended;
/// - left drag of a drawn point (within kPointGrabPixels): move it, the path recomputes live;
/// - Backspace: remove the last point; Delete: remove all; Escape: leave the tool (the drawn
///   path stays visible);
/// - wheel, middle and right drags still zoom and pan the view.
/// Whenever there are ≥ 2 points the path is tracked on a DebouncedJob (the JobProgressDialog
/// when it lasts, with Cancel); a change while it runs supersedes it: the newest points are
/// tracked and the stale result is dropped. The result replaces the posture path as one undoable edit (all the
/// results of one point drag merge into one). The drawn polyline is shown in the workspace
/// beside the tip trails, in the contact colour when the last tracking was refused. When the
/// posture path is replaced by anything else (a plan, an edit of a waypoint, undo), the drawn
/// polyline no longer describes it and goes.

#include <memory>
#include <vector>

#include <QObject>
#include <QPointF>
#include <QString>

#include <Eigen/Core>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/planning/tip_path_tracker.hpp"

class QAction;
class QWidget;

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

class JobProgressDialog;
class SceneDocument;

/// Douglas–Peucker: the points of `stroke` kept so that every dropped point lies within
/// `tolerance` of the simplified polyline (same units as the points); first and last kept.
std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& stroke, double tolerance);

/// Owns the action, the drawn points, the tracking job and its progress dialog.
class TipPathTool : public QObject {
  Q_OBJECT
 public:
  /// How near the cursor must be to a drawn point to drag it [px].
  static constexpr double kPointGrabPixels = 8.0;
  /// A press that moves farther than this draws freehand instead of clicking [px].
  static constexpr double kFreehandPixels = 6.0;
  /// Douglas–Peucker tolerance of a freehand stroke [px].
  static constexpr double kSimplifyPixels = 3.0;

  TipPathTool(SceneDocument* document, widgets::WorkspaceView* workspace, QWidget* dialogParent);
  ~TipPathTool() override;

  /// "Draw tip path" (checkable).
  QAction* drawAction() const { return draw_; }

  /// The drawn tip positions, world coordinates [m].
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// Replaces the drawn points and tracks them (when there are ≥ 2).
  void setPoints(std::vector<Eigen::Vector2d> points);
  /// Whether a tracking is under way (or about to start).
  bool isRunning() const { return job_.isBusy(); }
  /// Stops the tracking under way; nothing of it is applied.
  void cancel();
  /// Clearance, samples and bounds every tracking starts from.
  TipPathRequest& settings() { return settings_; }

 signals:
  /// A tracking ended: applied (ok) or not, with a one-line message for the status bar.
  void trackingFinished(bool ok, const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void setDrawMode(bool on);
  void pointsChanged();
  void start();
  /// On the GUI thread, once a tracking that was not superseded ended.
  void finish(const Result<TipPathResult>& result, bool cancelled, int dragId);
  /// Closes the progress dialog (if any) and says that the tracking was cancelled.
  void reportCancelled();
  void showPoints();
  int pointNear(const QPointF& pixel) const;

  SceneDocument* document_;
  widgets::WorkspaceView* workspace_;
  QWidget* dialogParent_;
  QAction* draw_ = nullptr;
  DebouncedJob job_;
  std::unique_ptr<JobProgressDialog> progress_;
  TipPathRequest settings_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<Posture> applied_;  ///< the waypoints of the last tracking applied
  bool failed_ = false;

  /// The mouse gesture in progress.
  struct Gesture {
    bool active = false;
    int point = -1;              ///< the drawn point being dragged, −1: a click or a stroke
    bool freehand = false;
    QPointF pressPixel;
    std::vector<Eigen::Vector2d> stroke;  ///< world points of a freehand stroke [m]
  };
  Gesture gesture_;
  int dragId_ = 0;        ///< merge key of the results of one point drag (0: no merging)
  int nextDragId_ = 1;
};

}  // namespace posturelab::gui
