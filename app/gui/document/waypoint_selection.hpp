// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The selected waypoint of the open scene — the one place it is stored. The posture view,
/// the properties panel, the workspace ghost and the obstacle-map slice follow its signal.

#include <QObject>

namespace posturelab::gui {

class SceneDocument;

/// Index of the selected waypoint (0-based, −1: none), kept inside the document's path.
class WaypointSelection : public QObject {
  Q_OBJECT
 public:
  explicit WaypointSelection(const SceneDocument* document, QObject* parent = nullptr);

  /// The selected waypoint (−1: none).
  int current() const { return current_; }

 public slots:
  /// Selects waypoint k (k beyond the path: none) and announces it, also when it did not
  /// change (the waypoint's value may have).
  void select(int k);
  /// Selects the current waypoint again, clamped to the last one if the path got shorter.
  void refresh();

 signals:
  /// The selection was set to k (−1: none). `changed`: a different waypoint than before
  /// (so the α0 slice of the obstacle map may have to follow).
  void selected(int k, bool changed);

 private:
  const SceneDocument* document_;
  int current_ = -1;
};

}  // namespace posturelab::gui
