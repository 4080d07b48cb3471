// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/waypoint_tip_tool.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"
#include "widgets/workspace_painter.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

WaypointTipTool::WaypointTipTool(SceneDocument* document, widgets::WorkspaceView* workspace, QObject* parent)
    : QObject(parent), document_(document), workspace_(workspace) {
  connect(workspace_, &widgets::WorkspaceView::waypointTipDragged, this, &WaypointTipTool::onTipDragged);
  workspace_->installEventFilter(this);
}

bool WaypointTipTool::eventFilter(QObject* watched, QEvent* event) {
  // the gesture says what it does before it starts: the pointer resting on the tip (no button
  // held), and Shift pressed or released there
  if (watched != workspace_) return false;
  bool shift = false;
  if (event->type() == QEvent::MouseMove) {
    const auto* move = static_cast<QMouseEvent*>(event);
    if (move->buttons() != Qt::NoButton) return false;
    pointer_ = move->position();
    shift = move->modifiers().testFlag(Qt::ShiftModifier);
  } else if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() != Qt::Key_Shift || key->isAutoRepeat()) return false;
    shift = event->type() == QEvent::KeyPress;
  } else {
    return false;
  }
  const QVector<QPointF>& ghost = workspace_->frame().waypointArm;
  if (ghost.size() < 2) return false;
  const QPointF d = pointer_ - workspace_->mapFromWorld(ghost.back());
  if (std::hypot(d.x(), d.y()) > widgets::kHandleGrab) return false;
  // after the view's own handling (it writes the cursor position on every move)
  const QString text = shift ? tr("Shift held: drag the tip around the base to turn α0 with the pointer; the tip stays")
                             : tr("Drag the tip to move it (α0 held); hold Shift and drag around the base to turn α0");
  QMetaObject::invokeMethod(this, [this, text] { emit message(text); }, Qt::QueuedConnection);
  return false;
}

void WaypointTipTool::onTipDragged(int k, QPointF targetTip, bool swingAlpha0, bool, int dragId) {
  const Scene& scene = document_->scene();
  const auto& waypoints = scene.path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  const Posture current = waypoints[static_cast<std::size_t>(k)];
  const double ell = scene.linkLengths().sum();
  const Eigen::Vector2d target = Eigen::Vector2d(targetTip.x(), targetTip.y()) - scene.arm.base;

  Result<Posture> solved = fail("no solution");
  bool held = false;  // a swing held at an end of the interval: its warning stays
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
      // the interval's turn (a multiple of 2π) that holds the waypoint's own α0
      const double turns = std::round((current[kAlpha0] - 0.5 * (range->lo + range->hi)) / (2.0 * std::numbers::pi));
      range->lo += turns * 2.0 * std::numbers::pi;
      range->hi += turns * 2.0 * std::numbers::pi;
      // the press was on the ghost's tip as drawn (the discrete arm's, a few mm from the curve
      // end): the pointer's turn is measured from there
      const QVector<QPointF>& ghost = workspace_->frame().waypointArm;
      const Eigen::Vector2d pressed =
          ghost.size() >= 2 ? Eigen::Vector2d(ghost.back().x(), ghost.back().y()) - scene.arm.base : tip;
      const double angle = std::atan2(pressed.y(), pressed.x());
      swing_ = {dragId, current, tip, *range, current[kA1] >= 0.0 ? IkBranch::Plus : IkBranch::Minus, angle, 0.0};
    }
    // α0 = α0(start) + the angle the pointer has turned about the base since the press,
    // unwrapped step by step (each step's turn taken in (−π, π]).
    const double angle = std::atan2(target.y(), target.x());
    swing_.turned += std::remainder(angle - swing_.lastAngle, 2.0 * std::numbers::pi);
    swing_.lastAngle = angle;
    const double wanted = swing_.start[kAlpha0] + swing_.turned;
    // the ends themselves are the edge of the closed form: a hair inside them
    const double inset = 1e-9 * (swing_.range.hi - swing_.range.lo);
    const double alpha0 = std::clamp(wanted, swing_.range.lo + inset, swing_.range.hi - inset);
    const QString interval = tr("[%1, %2] rad").arg(swing_.range.lo, 0, 'f', 3).arg(swing_.range.hi, 0, 'f', 3);
    held = alpha0 != wanted;
    if (held) {
      const QString text = tr("α0 = %1 is outside the reachable %2: held at %3")
                               .arg(wanted, 0, 'f', 3)
                               .arg(interval)
                               .arg(alpha0, 0, 'f', 3);
      workspace_->setUnreachableTarget(targetTip, text);
      emit message(text);
    } else {
      emit message(tr("Shift-drag: α0 = %1 rad follows the pointer's turn about the base, the tip stays; "
                      "reachable %2")
                       .arg(alpha0, 0, 'f', 3)
                       .arg(interval));
    }
    solved = inverseKinematics(swing_.tip, alpha0, ell, swing_.branch);
  }
  if (!solved) {
    workspace_->setUnreachableTarget(targetTip, tr("out of reach"));
    emit message(QString::fromStdString(solved.error()));
    return;
  }
  if (!held) workspace_->clearUnreachableTarget();
  if (*solved == current) return;
  document_->undoStack()->push(new WaypointMoveCommand(document_, k, current, *solved, dragId));
}

}  // namespace posturelab::gui
