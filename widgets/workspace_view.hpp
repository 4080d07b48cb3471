// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workspace: the arm, its desired ghost, the serpenoid curve, tip trails and obstacles
/// in world metres (y up), with zoom, pan and fit, and obstacle / waypoint editing that only
/// *emits intents*: the app changes the scene and feeds the result back through the setters.

#include <QPixmap>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <QVector>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "posturelab/model/obstacle.hpp"
#include "widgets/workspace_painter.hpp"

namespace posturelab::widgets {

/// Custom-painted view of the planar workspace.
///
/// Mouse and keys (when the view has focus):
/// - wheel: zoom about the cursor; middle or right drag, or left drag on empty space: pan;
///   F: fit the scene (also the slot fitToScene()).
/// - left click on an obstacle: select it (outline and handles) → obstacleSelected(index);
///   drag its body: move; drag a handle: resize (circle radius, box size), rotate (box, the
///   round handle above it) or move one polygon vertex → obstacleDragged(…).
/// - Delete / Backspace: deleteObstacleRequested(selected); Ctrl+D: duplicateObstacleRequested.
/// - left drag of the tip handle of the selected waypoint's ghost → waypointTipDragged(…),
///   Shift held: swing α0 (keep the tip's reach, rotate the posture).
class WorkspaceView : public QWidget {
  Q_OBJECT
 public:
  explicit WorkspaceView(QWidget* parent = nullptr);
  ~WorkspaceView() override;

  // ---- data to show (none of these emits a signal) ----

  /// The actual arm at the playback time: joint positions [m], base first, tip last (n+1
  /// points). Empty: not drawn.
  void setActualArm(const QVector<QPointF>& joints);
  /// The desired arm q_d at the playback time, drawn as a translucent ghost (n+1 points [m]).
  void setDesiredArm(const QVector<QPointF>& joints);
  /// Width of every link [m] (capsule diameter), > 0. Default 0.02 m.
  void setLinkWidth(double width);
  /// The continuous serpenoid curve of the desired posture, a polyline [m]. Empty: not drawn.
  void setCurve(const QVector<QPointF>& curve);
  /// The whole desired and actual tip trails of the run [m] (one point per sample).
  /// Only the first `setTrailShownCount` points are drawn.
  void setTipTrails(const QVector<QPointF>& desired, const QVector<QPointF>& actual);
  /// How many trail points to draw (the samples up to the playback time); −1: all.
  void setTrailShownCount(int count);
  /// The scene's obstacles in scene order (indices in every signal refer to this order).
  void setObstacles(const std::vector<Obstacle>& obstacles);
  /// Obstacles in contact with the arm and the links (0-based, link 1 = 0) touching them,
  /// at the playback time: both drawn in the contact colour. Empty vectors: no contact.
  void setContacts(const QVector<int>& obstacleIndices, const QVector<int>& linkIndices);
  /// The contact points at the playback time (dots; arrows of force × `arrowScale` [m/N] where
  /// the plant reports a force). Empty: none.
  void setContactPoints(const QVector<WorkspaceContact>& points, double arrowScale);
  /// A persistent banner across the top with the whole message (e.g. why the run diverged);
  /// empty: none.
  void setBanner(const QString& text);
  /// The selected waypoint k (0-based) and its arm posture (n+1 joint positions [m]), drawn
  /// as a ghost with a draggable tip handle. k < 0 or empty joints: no waypoint selected.
  void setWaypointGhost(int k, const QVector<QPointF>& joints);
  /// Shows that a tip drag target cannot be reached: a red dashed line from the ghost's tip
  /// to `target` [m] and the label `message` (default "out of reach"). Cleared by
  /// clearUnreachableTarget() or by the next setWaypointGhost.
  void setUnreachableTarget(const QPointF& target, const QString& message = QString());
  void clearUnreachableTarget();
  /// The playback parts of `frame` (actual and desired arm, curve, tip trails and how many of
  /// their points are drawn, contacts, contact points and their arrow scale); obstacles, link
  /// width, the waypoint ghost, the banner and the overlay text stay as they are. One repaint.
  void setPlaybackFrame(const WorkspaceFrame& frame);
  /// The tip polyline the user draws (app's Draw tip path tool) [m]; `failed`: its last
  /// tracking was refused (drawn in the contact colour). Empty: not drawn.
  void setDrawnTipPath(const QVector<QPointF>& points, bool failed);
  /// Optional status text drawn in the top-left corner (e.g. "t = 1.23 s  collision"). Empty: none.
  void setOverlayText(const QString& text);

  // ---- selection and view ----

  /// Selected obstacle index, −1 for none.
  int selectedObstacle() const { return chrome_.selectedObstacle; }
  /// Everything shown, as plain data (what exports paint with paintWorkspace).
  const WorkspaceFrame& frame() const { return frame_; }
  /// The interactive chrome over the frame (selection, tip handle, unreachable target).
  const WorkspaceChrome& chrome() const { return chrome_; }
  /// The current view: centre, zoom and the widget's size.
  WorkspaceTransform viewTransform() const;
  /// Pixels per metre of the current view.
  double pixelsPerMetre() const { return pixelsPerMetre_; }
  /// World point [m] (y up) shown at the centre of the widget.
  QPointF viewCentre() const { return centre_; }
  /// Sets the view: `centre` [m] at the widget centre, `pixelsPerMetre` > 0. Like a zoom by the
  /// user, it ends refitting on resize.
  void setView(const QPointF& centre, double pixelsPerMetre);
  /// True while the view refits the scene whenever it is resized: from the start and after
  /// fitToScene() (F, double-click) until the user zooms or pans.
  bool followsFit() const { return followsFit_; }
  /// Widget pixel → world point [m].
  QPointF mapToWorld(const QPointF& pixel) const;
  /// World point [m] → widget pixel.
  QPointF mapFromWorld(const QPointF& world) const;
  /// The world rectangle [m] that holds everything drawn (arm, ghosts, curve, trails, obstacles).
  QRectF sceneBounds() const;

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {200, 150}; }

 public slots:
  /// Zooms and pans so sceneBounds() fills the view with a margin (key F).
  void fitToScene();
  /// Selects obstacle `index` (−1: none) without emitting obstacleSelected.
  void setSelectedObstacle(int index);

 signals:
  /// The user selected an obstacle by clicking it (−1: clicked empty space and deselected).
  void obstacleSelected(int index);
  /// The user is moving, resizing or rotating obstacle `index`. `before` is the obstacle as
  /// it was when the drag started (the same in every emission of one drag), `after` the
  /// obstacle as the user wants it now. Emitted on every mouse move with finished = false and
  /// once on release with finished = true; an undo command can merge all emissions with the
  /// same `dragId` into one step (each press starts a new id).
  void obstacleDragged(int index, const posturelab::Obstacle& before,
                       const posturelab::Obstacle& after, bool finished, int dragId);
  /// Delete pressed with obstacle `index` selected.
  void deleteObstacleRequested(int index);
  /// Ctrl+D pressed with obstacle `index` selected.
  void duplicateObstacleRequested(int index);
  /// The user drags the tip of waypoint k's ghost to `targetTip` [m]. swingAlpha0 (Shift held):
  /// keep a1, a2 and pick α0 (swing the arm), otherwise the app solves inverse kinematics
  /// holding α0 as it sees fit. finished = true once on release. Same dragId rule as above.
  void waypointTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool finished, int dragId);
  /// The world position [m] under the cursor, for a status bar.
  void cursorMoved(QPointF world);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  struct Interaction;
  /// Outline of obstacle `index` in widget pixels (circles as a 48-gon).
  QPolygonF obstacleHitPolygon(int index) const;
  /// Resize / vertex handles of obstacle `index` [px].
  QVector<QPointF> handlePixels(int index) const;
  /// The round rotation handle above a box [px].
  QPointF rotateHandlePixel(const BoxObstacle& box) const;
  /// Topmost obstacle under a pixel, −1 for none.
  int obstacleAt(const QPointF& pixel) const;
  /// The obstacle being dragged as it would be with the cursor at `world` [m].
  Obstacle draggedObstacle(const QPointF& world, Qt::KeyboardModifiers modifiers) const;
  void updateHoverCursor(const QPointF& pixel);
  /// Shows `centre` [m] at `pixelsPerMetre` without changing followsFit().
  void showView(const QPointF& centre, double pixelsPerMetre);

  WorkspaceFrame frame_;
  WorkspaceChrome chrome_;
  QPixmap background_;  ///< paintWorkspaceBackground's picture for backgroundKey_
  std::optional<WorkspaceBackgroundKey> backgroundKey_;

  QPointF centre_{0.4, 0.0};
  double pixelsPerMetre_ = 600.0;
  bool fittedOnce_ = false;
  bool followsFit_ = true;

  std::unique_ptr<Interaction> interaction_;
  int nextDragId_ = 1;
};

}  // namespace posturelab::widgets
