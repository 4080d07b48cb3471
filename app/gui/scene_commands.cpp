// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/scene_commands.hpp"

#include <utility>

#include <QCoreApplication>
#include <nlohmann/json.hpp>

#include "app/gui/scene_document.hpp"
#include "engine/io/scene_json.hpp"

namespace posturelab::gui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("SceneCommands", text); }

QString obstacleEditText(ObstacleEditKind kind) {
  switch (kind) {
    case ObstacleEditKind::Move: return tr("Move obstacle");
    case ObstacleEditKind::Resize: return tr("Resize obstacle");
    case ObstacleEditKind::Rotate: return tr("Rotate obstacle");
    case ObstacleEditKind::MoveVertex: return tr("Move polygon vertex");
  }
  return tr("Edit obstacle");
}

/// Which part of the scene a JSON pointer names.
SceneChanges changeOfPointer(const std::string& pointer) {
  if (pointer.rfind("/obstacles", 0) == 0) return SceneChange::Obstacles;
  if (pointer.rfind("/path", 0) == 0) return SceneChange::Path;
  return SceneChange::Other;
}

}  // namespace

ObstacleEditCommand::ObstacleEditCommand(SceneDocument* document, int index, Obstacle before,
                                         Obstacle after, ObstacleEditKind kind, int dragId)
    : QUndoCommand(obstacleEditText(kind)),
      document_(document),
      index_(index),
      before_(std::move(before)),
      after_(std::move(after)),
      kind_(kind),
      dragId_(dragId) {}

void ObstacleEditCommand::undo() { document_->setObstacle(index_, before_); }
void ObstacleEditCommand::redo() { document_->setObstacle(index_, after_); }

bool ObstacleEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const ObstacleEditCommand*>(other);
  if (next == nullptr || dragId_ == 0 || next->dragId_ != dragId_ || next->index_ != index_ ||
      next->kind_ != kind_)
    return false;
  after_ = next->after_;
  return true;
}

AddObstacleCommand::AddObstacleCommand(SceneDocument* document, int index, Obstacle obstacle,
                                       const QString& text)
    : QUndoCommand(text), document_(document), index_(index), obstacle_(std::move(obstacle)) {}

void AddObstacleCommand::undo() { document_->removeObstacle(index_); }
void AddObstacleCommand::redo() { document_->insertObstacle(index_, obstacle_); }

DeleteObstacleCommand::DeleteObstacleCommand(SceneDocument* document, int index)
    : QUndoCommand(tr("Delete obstacle")), document_(document), index_(index) {
  const Scene& scene = document->scene();
  obstacle_ = scene.obstacles.at(static_cast<std::size_t>(index));
  if (index < static_cast<int>(scene.obstacleExtra.size()))
    extra_ = scene.obstacleExtra[static_cast<std::size_t>(index)];
}

void DeleteObstacleCommand::undo() {
  // The unknown keys of the obstacle come back with it.
  if (extra_.has_value()) {
    Scene scene = document_->scene();
    scene.obstacles.insert(scene.obstacles.begin() + index_, obstacle_);
    if (index_ <= static_cast<int>(scene.obstacleExtra.size()))
      scene.obstacleExtra.insert(scene.obstacleExtra.begin() + index_, *extra_);
    document_->replaceScene(scene, SceneChange::Obstacles);
    return;
  }
  document_->insertObstacle(index_, obstacle_);
}

void DeleteObstacleCommand::redo() { document_->removeObstacle(index_); }

WaypointMoveCommand::WaypointMoveCommand(SceneDocument* document, int k, const Posture& before,
                                         const Posture& after, int dragId)
    : QUndoCommand(tr("Move waypoint %1").arg(k + 1)),
      document_(document),
      k_(k),
      before_(before),
      after_(after),
      dragId_(dragId) {}

void WaypointMoveCommand::undo() { document_->setWaypoint(k_, before_); }
void WaypointMoveCommand::redo() { document_->setWaypoint(k_, after_); }

bool WaypointMoveCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const WaypointMoveCommand*>(other);
  if (next == nullptr || dragId_ == 0 || next->dragId_ != dragId_ || next->k_ != k_) return false;
  after_ = next->after_;
  return true;
}

InsertWaypointCommand::InsertWaypointCommand(SceneDocument* document, int k,
                                             const Posture& waypoint)
    : QUndoCommand(tr("Insert waypoint")), document_(document), k_(k), waypoint_(waypoint) {}

void InsertWaypointCommand::undo() { document_->removeWaypoint(k_); }
void InsertWaypointCommand::redo() { document_->insertWaypoint(k_, waypoint_); }

DeleteWaypointCommand::DeleteWaypointCommand(SceneDocument* document, int k)
    : QUndoCommand(tr("Delete waypoint %1").arg(k + 1)),
      document_(document),
      k_(k),
      waypoint_(document->scene().path.waypoints.at(static_cast<std::size_t>(k))) {}

void DeleteWaypointCommand::undo() { document_->insertWaypoint(k_, waypoint_); }
void DeleteWaypointCommand::redo() { document_->removeWaypoint(k_); }

ReorderWaypointCommand::ReorderWaypointCommand(SceneDocument* document, int from, int to)
    : QUndoCommand(tr("Reorder waypoints")), document_(document), from_(from), to_(to) {}

void ReorderWaypointCommand::undo() { document_->moveWaypoint(to_, from_); }
void ReorderWaypointCommand::redo() { document_->moveWaypoint(from_, to_); }

Result<QUndoCommand*> PropertyEditCommand::create(SceneDocument* document,
                                                  const std::string& pointer,
                                                  const std::string& valueJson, int mergeKey) {
  nlohmann::ordered_json file;
  nlohmann::ordered_json value;
  try {
    file = nlohmann::ordered_json::parse(sceneToJson(document->scene()));
    value = nlohmann::ordered_json::parse(valueJson);
  } catch (const nlohmann::json::exception& error) {
    return fail(pointer + ": not a JSON value: " + error.what());
  }
  try {
    file[nlohmann::ordered_json::json_pointer(pointer)] = value;
  } catch (const nlohmann::json::exception& error) {
    return fail(pointer + ": " + error.what());
  }
  Result<Scene> edited = parseSceneDocument(file);
  if (!edited) return fail(edited.error());
  QUndoCommand* command =
      new PropertyEditCommand(document, pointer, document->scene(), std::move(edited).value(), mergeKey);
  return command;
}

PropertyEditCommand::PropertyEditCommand(SceneDocument* document, std::string pointer,
                                         Scene before, Scene after, int mergeKey)
    : QUndoCommand(tr("Set %1").arg(QString::fromStdString(pointer))),
      document_(document),
      pointer_(std::move(pointer)),
      before_(std::move(before)),
      after_(std::move(after)),
      mergeKey_(mergeKey) {}

void PropertyEditCommand::undo() { document_->replaceScene(before_, changeOfPointer(pointer_)); }
void PropertyEditCommand::redo() { document_->replaceScene(after_, changeOfPointer(pointer_)); }

bool PropertyEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const PropertyEditCommand*>(other);
  if (next == nullptr || mergeKey_ == 0 || next->mergeKey_ != mergeKey_ ||
      next->pointer_ != pointer_)
    return false;
  after_ = next->after_;
  return true;
}

}  // namespace posturelab::gui
