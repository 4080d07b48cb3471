// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/tools/waypoint_tool.hpp"

#include <algorithm>

#include <QUndoStack>

#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/document/waypoint_selection.hpp"
#include "widgets/posture_space_view.hpp"

namespace posturelab::gui {

WaypointTool::WaypointTool(SceneDocument* document, WaypointSelection* selection,
                           widgets::PostureSpaceView* postureSpace, QObject* parent)
    : QObject(parent), document_(document), selection_(selection) {
  using widgets::PostureSpaceView;
  connect(postureSpace, &PostureSpaceView::waypointSelected, selection_, &WaypointSelection::select);
  connect(postureSpace, &PostureSpaceView::waypointDragged, this, &WaypointTool::onDragged);
  connect(postureSpace, &PostureSpaceView::waypointInsertRequested, this,
          [this](int index, const Posture& posture) {
            document_->undoStack()->push(new InsertWaypointCommand(document_, index, posture));
            selection_->select(index);
          });
  connect(postureSpace, &PostureSpaceView::waypointRemoveRequested, this, &WaypointTool::remove);
  connect(postureSpace, &PostureSpaceView::waypointMoveRequested, this, [this](int from, int to) {
    const int count = static_cast<int>(document_->scene().path.waypoints.size());
    if (from < 0 || from >= count || to < 0 || to >= count || from == to) return;
    document_->undoStack()->push(new ReorderWaypointCommand(document_, from, to));
    selection_->select(to);
  });
}

void WaypointTool::onDragged(int k, const Posture&, const Posture& after, bool, int dragId) {
  const auto& waypoints = document_->scene().path.waypoints;
  if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
  if (k != selection_->current()) selection_->select(k);
  const Posture current = waypoints[static_cast<std::size_t>(k)];
  if (after == current) return;
  document_->undoStack()->push(new WaypointMoveCommand(document_, k, current, after, dragId));
}

void WaypointTool::remove(int k) {
  const int count = static_cast<int>(document_->scene().path.waypoints.size());
  if (k < 0 || k >= count) return;
  if (count <= 2) {
    emit message(tr("A path needs at least two waypoints"));
    return;
  }
  document_->undoStack()->push(new DeleteWaypointCommand(document_, k));
  selection_->select(std::min(k, count - 2));
}

void WaypointTool::deleteSelected() { remove(selection_->current()); }

}  // namespace posturelab::gui
