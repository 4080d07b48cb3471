// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/scene_commands.hpp"

#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include <QCoreApplication>
#include <QUndoStack>

#include "app/gui/document/scene_document.hpp"
#include "app/gui/document/workbench_retime.hpp"
#include "posturelab/io/scene_validation.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::gui {

namespace {

/// This file's translation context: lupdate reads a qualified Tr::tr("…") as a text of it.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(SceneCommands)
};

QString obstacleEditText(ObstacleEditKind kind) {
  switch (kind) {
    case ObstacleEditKind::Move: return Tr::tr("Move obstacle");
    case ObstacleEditKind::Resize: return Tr::tr("Resize obstacle");
    case ObstacleEditKind::Rotate: return Tr::tr("Rotate obstacle");
    case ObstacleEditKind::MoveVertex: return Tr::tr("Move polygon vertex");
  }
  return Tr::tr("Edit obstacle");
}

/// Which part of the scene an edit touches.
SceneChanges changeOf(const SceneEdit& edit) {
  return editsPath(edit) ? SceneChanges(SceneChange::Path) : SceneChanges(SceneChange::Other);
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
    : QUndoCommand(Tr::tr("Delete obstacle")),
      document_(document),
      index_(index),
      obstacle_(document->scene().obstacles.at(static_cast<std::size_t>(index))) {}

void DeleteObstacleCommand::undo() { document_->insertObstacle(index_, obstacle_); }
void DeleteObstacleCommand::redo() { document_->removeObstacle(index_); }

WaypointMoveCommand::WaypointMoveCommand(SceneDocument* document, int k, const Posture& before,
                                         const Posture& after, int dragId)
    : QUndoCommand(Tr::tr("Move waypoint %1").arg(k + 1)),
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
    : QUndoCommand(Tr::tr("Insert waypoint")), document_(document), k_(k), waypoint_(waypoint) {}

void InsertWaypointCommand::undo() { document_->removeWaypoint(k_); }
void InsertWaypointCommand::redo() { document_->insertWaypoint(k_, waypoint_); }

DeleteWaypointCommand::DeleteWaypointCommand(SceneDocument* document, int k)
    : QUndoCommand(Tr::tr("Delete waypoint %1").arg(k + 1)),
      document_(document),
      k_(k),
      waypoint_(document->scene().path.waypoints.at(static_cast<std::size_t>(k))) {}

void DeleteWaypointCommand::undo() { document_->insertWaypoint(k_, waypoint_); }
void DeleteWaypointCommand::redo() { document_->removeWaypoint(k_); }

ReorderWaypointCommand::ReorderWaypointCommand(SceneDocument* document, int from, int to)
    : QUndoCommand(Tr::tr("Reorder waypoints")), document_(document), from_(from), to_(to) {}

void ReorderWaypointCommand::undo() { document_->moveWaypoint(to_, from_); }
void ReorderWaypointCommand::redo() { document_->moveWaypoint(from_, to_); }

QString sceneEditText(const SceneEdit& edit) {
  const auto name = [](std::string_view text) { return widgets::displayText(text); };
  const auto number = [](double value) { return QString::number(value, 'g', 6); };
  return std::visit(
      [&](const auto& e) -> QString {
        using Edit = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<Edit, edit::SetControllerType>)
          return Tr::tr("Set controller to %1").arg(name(displayName(e.type)));
        else if constexpr (std::is_same_v<Edit, edit::SetGain>)
          return (e.gain == Gain::Kp ? Tr::tr("Set Kp to %1") : Tr::tr("Set Kv to %1")).arg(number(e.value));
        else if constexpr (std::is_same_v<Edit, edit::SetTimingProfile>)
          return Tr::tr("Set timing profile to %1").arg(name(displayName(e.profile)));
        else if constexpr (std::is_same_v<Edit, edit::SetDuration>)
          return Tr::tr("Set duration to %1 s").arg(number(e.seconds));
        else if constexpr (std::is_same_v<Edit, edit::SetInterpolation>)
          return Tr::tr("Set path interpolation to %1").arg(name(displayName(e.interpolation)));
        else if constexpr (std::is_same_v<Edit, edit::SetTimeStep>)
          return Tr::tr("Set time step to %1 s").arg(number(e.seconds));
        else if constexpr (std::is_same_v<Edit, edit::SetIntegrator>)
          return Tr::tr("Set integrator to %1").arg(name(displayName(e.integrator)));
        else if constexpr (std::is_same_v<Edit, edit::SetPlant>)
          return Tr::tr("Set plant to %1").arg(name(displayName(e.plant)));
        else if constexpr (std::is_same_v<Edit, edit::SetLinkCount>)
          return Tr::tr("Set number of links to %1").arg(e.links);
        else if constexpr (std::is_same_v<Edit, edit::SetLinkLength>)
          return Tr::tr("Set link length to %1 m").arg(number(e.metres));
        else if constexpr (std::is_same_v<Edit, edit::SetLinkMass>)
          return Tr::tr("Set link mass to %1 kg").arg(number(e.kilograms));
        else if constexpr (std::is_same_v<Edit, edit::SetGravity>)
          return Tr::tr("Set gravity to %1 m/s²").arg(number(e.acceleration));
        else if constexpr (std::is_same_v<Edit, edit::SetTorqueLimit>)
          return e.newtonMetres == 0.0 ? Tr::tr("Remove torque limit") : Tr::tr("Set torque limit to %1 N·m").arg(number(e.newtonMetres));
        else if constexpr (std::is_same_v<Edit, edit::SetSpeedLimit>)
          return e.radiansPerSecond == 0.0 ? Tr::tr("Remove speed limit")
                                           : Tr::tr("Set speed limit to %1 rad/s").arg(number(e.radiansPerSecond));
        else if constexpr (std::is_same_v<Edit, edit::SetJointTorqueLimit>)
          return Tr::tr("Set joint %1 torque limit to %2 N·m").arg(e.joint + 1).arg(number(e.newtonMetres));
        else if constexpr (std::is_same_v<Edit, edit::SetJointSpeedLimit>)
          return Tr::tr("Set joint %1 speed limit to %2 rad/s").arg(e.joint + 1).arg(number(e.radiansPerSecond));
        else
          return Tr::tr("Set torque fraction to %1").arg(number(e.fraction));
      },
      edit);
}

Result<QUndoCommand*> SceneEditCommand::create(SceneDocument* document, const SceneEdit& edit, int mergeKey) {
  // Refused before the retiming that applySceneEdit makes on this (the GUI) thread.
  if (!checkSceneEdit(document->scene(), edit))
    if (auto refusal = workbenchRetimeRefusal(withSceneEdit(document->scene(), edit)))
      return fail(refusal->toStdString());
  Result<Scene> edited = applySceneEdit(document->file(), edit);
  if (!edited) return edited.failure();
  QUndoCommand* command = new SceneEditCommand(document, edit, document->scene(), std::move(edited).value(), mergeKey);
  return command;
}

SceneEditCommand::SceneEditCommand(SceneDocument* document, SceneEdit edit, Scene before, Scene after,
                                   int mergeKey)
    : QUndoCommand(sceneEditText(edit)),
      document_(document),
      edit_(std::move(edit)),
      before_(std::move(before)),
      after_(std::move(after)),
      mergeKey_(mergeKey) {}

void SceneEditCommand::undo() { document_->replaceScene(before_, changeOf(edit_)); }
void SceneEditCommand::redo() { document_->replaceScene(after_, changeOf(edit_)); }

bool SceneEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const SceneEditCommand*>(other);
  if (next == nullptr || mergeKey_ == 0 || next->mergeKey_ != mergeKey_ || !sameSetting(edit_, next->edit_))
    return false;
  edit_ = next->edit_;
  after_ = next->after_;
  setText(next->text());
  // Turned back to where it started: the step does nothing and leaves the stack.
  if (after_ == before_) setObsolete(true);
  return true;
}

Result<std::monostate> pushGains(SceneDocument* document, double kp, double kv) {
  auto setKp = SceneEditCommand::create(document, edit::SetGain{Gain::Kp, kp});
  if (!setKp) return setKp.failure();
  QUndoStack* stack = document->undoStack();
  stack->beginMacro(Tr::tr("Set gains Kp %1, Kv %2")
                        .arg(kp, 0, 'g', 4)
                        .arg(kv, 0, 'g', 4));
  stack->push(*setKp);
  auto setKv = SceneEditCommand::create(document, edit::SetGain{Gain::Kv, kv});
  if (setKv) stack->push(*setKv);
  stack->endMacro();
  if (!setKv) return setKv.failure();
  return std::monostate{};
}

}  // namespace posturelab::gui
