// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Dragging the tip of the selected waypoint's ghost in the workspace. A plain drag solves the
/// paper's closed form (5) with α0 held, on the branch of the waypoint's own a1, so that the
/// curve end follows the mouse. A Shift-drag keeps the curve end where it was when the drag
/// started and swings α0 inside its reachable interval atan2(y, x) ± J0⁻¹(d/ℓ): α0 turns by the
/// angle the pointer turns about the arm's base (the press is on the tip, so the tip itself
/// cannot be the pivot), held at the interval's ends; the status bar says so during the drag,
/// and before it, while the pointer rests on the tip (what a drag and a Shift-drag do; with
/// Shift held, what the Shift-drag does: the tool watches the view's pointer and Shift key).
/// One undo step per drag; an unreachable target is shown in the workspace and reported.

#include <QObject>
#include <QPointF>
#include <QString>

#include <Eigen/Core>

#include "posturelab/core/posture.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

class SceneDocument;

/// Workspace tip drags → inverse kinematics → waypoint moves.
class WaypointTipTool : public QObject {
  Q_OBJECT
 public:
  WaypointTipTool(SceneDocument* document, widgets::WorkspaceView* workspace, QObject* parent = nullptr);

 signals:
  /// A one-line message for the status bar (why a target cannot be reached).
  void message(const QString& text);

 protected:
  /// The view's pointer moves (no button) and Shift key: the hint on the tip (file comment).
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// One step of a drag of waypoint k's tip to `targetTip` [m] (world).
  void onTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool finished, int dragId);

  SceneDocument* document_;
  widgets::WorkspaceView* workspace_;
  QPointF pointer_{-1e9, -1e9};  ///< where the pointer last moved in the view [px]

  /// The Shift-drag in progress: start posture, curve end, α0 interval.
  struct Swing {
    int dragId = 0;
    Posture start = Posture::Zero();
    Eigen::Vector2d tip = Eigen::Vector2d::Zero();  ///< relative to the base [m]
    Alpha0Range range;
    IkBranch branch = IkBranch::Plus;
    double lastAngle = 0.0;  ///< the pointer's angle about the base at the last step [rad]
    double turned = 0.0;     ///< its turn since the press, unwrapped [rad]
  };
  Swing swing_;
};

}  // namespace posturelab::gui
