// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/waypoint_selection.hpp"

#include "app/gui/document/scene_document.hpp"

namespace posturelab::gui {

WaypointSelection::WaypointSelection(const SceneDocument* document, QObject* parent)
    : QObject(parent), document_(document) {}

void WaypointSelection::select(int k) {
  const int count = static_cast<int>(document_->scene().path.waypoints.size());
  if (k >= count) k = -1;
  const bool changed = k >= 0 && (current_ < 0 || current_ >= count || k != current_);
  current_ = k;
  emit selected(k, changed);
}

void WaypointSelection::refresh() {
  const int count = static_cast<int>(document_->scene().path.waypoints.size());
  select(current_ >= count ? count - 1 : current_);
}

}  // namespace posturelab::gui
