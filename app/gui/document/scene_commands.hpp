// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One QUndoCommand per user action on the scene. Commands hold the values before and after
/// the action and apply them through SceneDocument's mutators. The steps of one mouse drag
/// carry the same drag id and merge (mergeWith) into one undo step; drag id 0 never merges.

#include <string>

#include <QString>
#include <QUndoCommand>

#include "posturelab/model/obstacle.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/scene_edit.hpp"

namespace posturelab::gui {

class SceneDocument;

/// How an obstacle edit changes the obstacle (each kind is its own undo text and merge id).
enum class ObstacleEditKind { Move, Resize, Rotate, MoveVertex };

/// Command ids for mergeWith (QUndoCommand::id). No `: int` base: lupdate's parser loses the
/// classes below behind it, and with them the translation context of their texts.
enum CommandId {
  kObstacleEditId = 1001,
  kWaypointMoveId = 1002,
  kSceneEditId = 1003,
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
  Obstacle obstacle_;  ///< with its id: undo brings back its unknown keys too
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

/// One typed scene edit (engine/model/scene_edit.hpp): set a gain, the duration, the
/// integrator, … The edit is applied and validated by the engine; an invalid value is refused
/// (create fails with the engine's message, naming the key) and nothing changes. Successive
/// edits of the same setting with the same non-zero merge key (a spin box being turned) merge
/// into one undo step; its text says what it sets, for people ("Set Kp to 4.5").
class SceneEditCommand : public QUndoCommand {
 public:
  static Result<QUndoCommand*> create(SceneDocument* document, const SceneEdit& edit, int mergeKey = 0);
  void undo() override;
  void redo() override;
  int id() const override { return kSceneEditId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SceneEditCommand(SceneDocument* document, SceneEdit edit, Scene before, Scene after, int mergeKey);
  SceneDocument* document_;
  SceneEdit edit_;
  Scene before_;
  Scene after_;
  int mergeKey_;
};

/// The undo text of an edit: "Set Kp to 4.5", "Set integrator to RK4".
QString sceneEditText(const SceneEdit& edit);

/// Sets Kp and Kv (uniform) as one undo step ("Set gains Kp 4.5, Kv 0.02"): two edits, the
/// second made on the scene the first leaves. A refused Kp pushes nothing; a refused Kv leaves
/// the Kp edit alone in the step. Either refusal is returned as the engine's one-line reason.
Result<std::monostate> pushGains(SceneDocument* document, double kp, double kv);

}  // namespace posturelab::gui
