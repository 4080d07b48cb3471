// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Dragging the tip of the selected waypoint's ghost in the workspace. A plain drag solves the
/// paper's closed form (5) with α0 held, on the branch of the waypoint's own a1, so that the
/// curve end follows the mouse. A Shift-drag keeps the curve end where it was when the drag
/// started and swings α0 inside its reachable interval atan2(y, x) ± J0⁻¹(d/ℓ): the horizontal
/// mouse motion maps linearly onto α0, kSwingPixelsPerInterval for the whole interval. One
/// undo step per drag; an unreachable target is shown in the workspace and reported.

#include <QObject>
#include <QPointF>
#include <QString>

#include <Eigen/Core>

#include "engine/core/posture.hpp"
#include "engine/kinematics/inverse_kinematics.hpp"

namespace posturelab::widgets {
class WorkspaceView;
}

namespace posturelab::gui {

class SceneDocument;

/// Workspace tip drags → inverse kinematics → waypoint moves.
class WaypointTipTool : public QObject {
  Q_OBJECT
 public:
  /// Pixels of horizontal mouse motion that swing α0 across its whole reachable interval.
  static constexpr double kSwingPixelsPerInterval = 400.0;

  WaypointTipTool(SceneDocument* document, widgets::WorkspaceView* workspace, QObject* parent = nullptr);

 signals:
  /// A one-line message for the status bar (why a target cannot be reached).
  void message(const QString& text);

 private:
  /// One step of a drag of waypoint k's tip to `targetTip` [m] (world).
  void onTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool finished, int dragId);

  SceneDocument* document_;
  widgets::WorkspaceView* workspace_;

  /// The Shift-drag in progress: start posture, curve end, α0 interval.
  struct Swing {
    int dragId = 0;
    Posture start = Posture::Zero();
    Eigen::Vector2d tip = Eigen::Vector2d::Zero();  ///< relative to the base [m]
    Alpha0Range range;
    IkBranch branch = IkBranch::Plus;
  };
  Swing swing_;
};

}  // namespace posturelab::gui
