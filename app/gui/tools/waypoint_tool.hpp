// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Waypoint editing in the posture space: drag (one undo step per drag), insert, remove (a
/// path keeps at least two waypoints), reorder, and Delete of the selected waypoint. Each
/// edit selects the waypoint it leaves behind.

#include <QObject>
#include <QString>

#include "posturelab/core/posture.hpp"

namespace posturelab::widgets {
class PostureSpaceView;
}

namespace posturelab::gui {

class SceneDocument;
class WaypointSelection;

/// Posture-space waypoint intents → undo commands and selection.
class WaypointTool : public QObject {
  Q_OBJECT
 public:
  WaypointTool(SceneDocument* document, WaypointSelection* selection,
               widgets::PostureSpaceView* postureSpace, QObject* parent = nullptr);

  /// Removes waypoint k (refused with a message when only two are left).
  void remove(int k);
  /// Removes the selected waypoint, if any.
  void deleteSelected();

 signals:
  /// A one-line message for the status bar.
  void message(const QString& text);

 private:
  void onDragged(int k, const Posture& before, const Posture& after, bool finished, int dragId);

  SceneDocument* document_;
  WaypointSelection* selection_;
};

}  // namespace posturelab::gui
