// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One QUndoCommand per user action on the scene. Commands hold the values before and after
/// the action and apply them through SceneDocument's mutators. The steps of one mouse drag
/// carry the same drag id and merge (mergeWith) into one undo step; drag id 0 never merges.

#include <optional>
#include <string>

#include <QString>
#include <QUndoCommand>

#include "engine/model/obstacle.hpp"
#include "engine/core/posture.hpp"
#include "engine/core/result.hpp"
#include "engine/model/scene.hpp"

namespace posturelab::gui {

class SceneDocument;

/// How an obstacle edit changes the obstacle (each kind is its own undo text and merge id).
enum class ObstacleEditKind { Move, Resize, Rotate, MoveVertex };

/// Command ids for mergeWith (QUndoCommand::id).
enum CommandId : int {
  kObstacleEditId = 1001,
  kWaypointMoveId = 1002,
  kPropertyEditId = 1003,
};

/// Move, resize or rotate an obstacle, or move one vertex of a polygon.
class ObstacleEditCommand : public QUndoCommand {
 public:
  /// @param index obstacle index; @param before / after the whole obstacle before and after;
  /// @param dragId the drag this step belongs to (0: not part of a drag, never merges).
  ObstacleEditCommand(SceneDocument* document, int index, Obstacle before, Obstacle after,
                      ObstacleEditKind kind, int dragId);
  void undo() override;
  void redo() override;
  int id() const override { return kObstacleEditId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SceneDocument* document_;
  int index_;
  Obstacle before_;
  Obstacle after_;
  ObstacleEditKind kind_;
  int dragId_;
};

/// Insert an obstacle (Add circle/box/polygon, Duplicate).
class AddObstacleCommand : public QUndoCommand {
 public:
  /// @param index position of the new obstacle; @param text undo text ("Add circle", …).
  AddObstacleCommand(SceneDocument* document, int index, Obstacle obstacle, const QString& text);
  void undo() override;
  void redo() override;

 private:
  SceneDocument* document_;
  int index_;
  Obstacle obstacle_;
};

/// Remove an obstacle.
class DeleteObstacleCommand : public QUndoCommand {
 public:
  DeleteObstacleCommand(SceneDocument* document, int index);
  void undo() override;
  void redo() override;

 private:
  SceneDocument* document_;
  int index_;
  Obstacle obstacle_;
  std::optional<ExtraKeys> extra_;
};

/// Move waypoint k in posture space (a drag in either view).
class WaypointMoveCommand : public QUndoCommand {
 public:
  WaypointMoveCommand(SceneDocument* document, int k, const Posture& before,
                      const Posture& after, int dragId);
  void undo() override;
  void redo() override;
  int id() const override { return kWaypointMoveId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SceneDocument* document_;
  int k_;
  Posture before_;
  Posture after_;
  int dragId_;
};

/// Insert a waypoint before position k.
class InsertWaypointCommand : public QUndoCommand {
 public:
  InsertWaypointCommand(SceneDocument* document, int k, const Posture& waypoint);
  void undo() override;
  void redo() override;

 private:
  SceneDocument* document_;
  int k_;
  Posture waypoint_;
};

/// Remove waypoint k.
class DeleteWaypointCommand : public QUndoCommand {
 public:
  DeleteWaypointCommand(SceneDocument* document, int k);
  void undo() override;
  void redo() override;

 private:
  SceneDocument* document_;
  int k_;
  Posture waypoint_;
};

/// Move waypoint `from` to position `to` in the path order.
class ReorderWaypointCommand : public QUndoCommand {
 public:
  ReorderWaypointCommand(SceneDocument* document, int from, int to);
  void undo() override;
  void redo() override;

 private:
  SceneDocument* document_;
  int from_;
  int to_;
};

/// Set one value of the scene file by JSON pointer ("/controller/kp", "/timing/duration").
/// The edited file is parsed and validated like a loaded one; an invalid value is refused
/// (create fails with the parser's message) and nothing changes.
class PropertyEditCommand : public QUndoCommand {
 public:
  /// @param pointer JSON pointer into the scene file; @param valueJson the new value as JSON
  /// text ("4.5", "\"pd\"", "[0.1, 0.2]"); @param mergeKey edits with the same pointer and the
  /// same non-zero key merge (a spin box being turned).
  static Result<QUndoCommand*> create(SceneDocument* document, const std::string& pointer,
                                      const std::string& valueJson, int mergeKey = 0);
  void undo() override;
  void redo() override;
  int id() const override { return kPropertyEditId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  PropertyEditCommand(SceneDocument* document, std::string pointer, Scene before, Scene after,
                      int mergeKey);
  SceneDocument* document_;
  std::string pointer_;
  Scene before_;
  Scene after_;
  int mergeKey_;
};

}  // namespace posturelab::gui
