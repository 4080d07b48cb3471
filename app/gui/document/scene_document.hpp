// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The open scene of the workbench: the Scene itself with the unknown keys of its file (kept for
/// saving, engine/io/scene_file.hpp), the file it came from, whether it has unsaved changes, and
/// the undo stack of the edits made to it. Every change goes through a
/// QUndoCommand (app/gui/document/scene_commands.hpp) that calls the mutators below; views never
/// change the scene.

#include <QFlags>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include "posturelab/model/obstacle.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/io/scene_file.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::gui {

/// What part of the scene an edit touched (so that listeners redo only what depends on it).
enum class SceneChange : unsigned {
  Obstacles = 0x1,  ///< obstacles added, removed or edited
  Path = 0x2,       ///< waypoints or interpolation
  Other = 0x4,      ///< arm, timing, controller, simulation, name
  Everything = 0x7,
};
Q_DECLARE_FLAGS(SceneChanges, SceneChange)
Q_DECLARE_OPERATORS_FOR_FLAGS(SceneChanges)

/// Owner of the current scene, its file path, its modified state and its undo stack.
class SceneDocument : public QObject {
  Q_OBJECT
 public:
  explicit SceneDocument(QObject* parent = nullptr);

  const Scene& scene() const { return file_.scene; }
  /// The scene with the unknown keys of its file: what saving writes.
  const SceneFile& file() const { return file_; }
  /// Absolute path of the file the scene was read from or last saved to; empty for a new scene.
  const QString& filePath() const { return filePath_; }
  /// True when the scene differs from what was last loaded or saved.
  bool isModified() const { return !undoStack_.isClean(); }
  QUndoStack* undoStack() { return &undoStack_; }

  /// Replaces the whole scene (New, Open): clears the undo history, the scene is unmodified.
  void reset(const SceneFile& file, const QString& filePath);
  /// Records that the scene now lives in `filePath` and is saved there (undo stack clean).
  void markSaved(const QString& filePath);
  /// Marks a scene just recovered from an autosave (after reset()): modified, its undo history
  /// starting here, until it is saved or replaced.
  void markRecovered();
  /// True from markRecovered() to the next save or reset().
  bool isRecovered() const { return recovered_; }

  // Mutators, for the undo commands only. Indices are 0-based; each emits sceneChanged.
  /// Replaces obstacle `index`; it stays the same obstacle (its id, and so its unknown keys, kept).
  void setObstacle(int index, const Obstacle& obstacle);
  /// Inserts `obstacle` before position `index` (index == count appends). One whose id another
  /// obstacle of the scene has (a duplicate) is inserted as a new obstacle (ObstacleId::None).
  void insertObstacle(int index, const Obstacle& obstacle);
  /// Removes obstacle `index`.
  void removeObstacle(int index);
  /// Replaces waypoint `k` [rad].
  void setWaypoint(int k, const Posture& waypoint);
  /// Inserts a waypoint before position `k` (k == count appends).
  void insertWaypoint(int k, const Posture& waypoint);
  /// Removes waypoint `k`.
  void removeWaypoint(int k);
  /// Moves waypoint `from` so that it ends up at position `to`.
  void moveWaypoint(int from, int to);
  /// Replaces the whole Scene (a property edit), keeping the file's unknown keys, file path
  /// and undo history.
  void replaceScene(const Scene& scene, SceneChanges what);

 signals:
  /// The scene changed; `what` says which part.
  void sceneChanged(posturelab::gui::SceneChanges what);
  /// The modified state flipped (QUndoStack::cleanChanged, inverted).
  void modifiedChanged(bool modified);
  /// The file path changed (open, save as, new).
  void filePathChanged(const QString& filePath);
  /// reset() replaced the whole scene (selection and view fits should start over).
  void sceneReplaced();

 private:
  /// A time-optimal scene's duration set to the retimed T of its (edited) path.
  void retimePath();
  SceneFile file_;
  QString filePath_;
  QUndoStack undoStack_;
  bool recovered_ = false;
};

}  // namespace posturelab::gui
