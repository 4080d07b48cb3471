// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/waypoint_tip_tool.hpp"

#include <QUndoStack>

#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "engine/kinematics/serpenoid_curve.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

WaypointTipTool::WaypointTipTool(SceneDocument* document, widgets::WorkspaceView* workspace, QObject* parent)
    : QObject(parent), document_(document), workspace_(workspace) {
  connect(workspace_, &widgets::WorkspaceView::waypointTipDragged, this, &WaypointTipTool::onTipDragged);
}

void WaypointTipTool::onTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool, int dragId) {
  const Scene& scene = document_->scene();
  const auto& waypoints = scene.path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  const Posture current = waypoints[static_cast<std::size_t>(k)];
  const double ell = scene.linkLengths().sum();
  const Eigen::Vector2d target = Eigen::Vector2d(targetTip.x(), targetTip.y()) - scene.arm.base;

  Result<Posture> solved = fail("no solution");
  if (!swingAlpha0) {
    // Paper's closed form (5) with α0 held, on the branch of the waypoint's own a1.
    const IkBranch branch = current[kA1] >= 0.0 ? IkBranch::Plus : IkBranch::Minus;
    solved = inverseKinematics(target, current[kAlpha0], ell, branch);
  } else {
    if (swing_.dragId != dragId) {
      // The curve end stays where it was when the drag started; α0 swings inside the
      // interval atan2(y, x) ± J0⁻¹(d/ℓ) that reaches it.
      const Eigen::Vector2d tip = serpenoidEndPoint(current, ell);
      Result<Alpha0Range> range = reachableAlpha0(tip, ell);
      if (!range) {
        workspace_->setUnreachableTarget(targetTip, QString::fromStdString(range.error()));
        return;
      }
      swing_ = {dragId, current, tip, *range, current[kA1] >= 0.0 ? IkBranch::Plus : IkBranch::Minus};
    }
    // α0 = α0(start) + Δx_px · (hi − lo) / kSwingPixelsPerInterval
    const double pixels = (target.x() - swing_.tip.x()) * workspace_->pixelsPerMetre();
    const double width = swing_.range.hi - swing_.range.lo;
    const double alpha0 = swing_.start[kAlpha0] + pixels * width / kSwingPixelsPerInterval;
    if (alpha0 < swing_.range.lo || alpha0 > swing_.range.hi) {
      const QString text = tr("α0 = %1 outside the reachable [%2, %3] rad")
                               .arg(alpha0, 0, 'f', 3)
                               .arg(swing_.range.lo, 0, 'f', 3)
                               .arg(swing_.range.hi, 0, 'f', 3);
      workspace_->setUnreachableTarget(targetTip, text);
      emit message(text);
      return;
    }
    solved = inverseKinematics(swing_.tip, alpha0, ell, swing_.branch);
  }
  if (!solved) {
    workspace_->setUnreachableTarget(targetTip, tr("out of reach"));
    emit message(QString::fromStdString(solved.error()));
    return;
  }
  workspace_->clearUnreachableTarget();
  if (*solved == current) return;
  document_->undoStack()->push(new WaypointMoveCommand(document_, k, current, *solved, dragId));
}

}  // namespace posturelab::gui
