// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/presenters/properties_presenter.hpp"

#include <algorithm>

#include <QAction>
#include <QActionGroup>
#include <QUndoStack>

#include "app/gui/document/obstacle_edit.hpp"
#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/runners/simulation_runner.hpp"
#include "widgets/workspace_view.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::gui {

QString controllerLabel(ControllerType type) {
  return widgets::displayText(displayName(type));
}

widgets::PropertiesValues propertiesOf(const Scene& scene) {
  widgets::PropertiesValues values;
  values.controller = scene.controller.type;
  const auto firstGain = [](const GainValue& gain) {
    if (const double* single = std::get_if<double>(&gain)) return *single;
    const auto& perJoint = std::get<std::vector<double>>(gain);
    return perJoint.empty() ? 0.0 : perJoint.front();
  };
  values.kp = firstGain(scene.controller.kp);
  values.kv = firstGain(scene.controller.kv);
  values.gainsPerJoint = std::holds_alternative<std::vector<double>>(scene.controller.kp) ||
                         std::holds_alternative<std::vector<double>>(scene.controller.kv);
  values.profile = scene.timing.profile;
  values.duration = scene.timing.duration;
  values.interpolation = scene.path.interpolation;
  values.dt = scene.simulation.dt;
  values.integrator = scene.simulation.integrator;
  values.plant = scene.simulation.plant;
  const auto& links = scene.arm.definition.links;
  values.links = static_cast<int>(links.size());
  if (!links.empty()) {
    values.linkLength = links.front().length;
    values.linkMass = links.front().mass;
  }
  values.linksDiffer = std::any_of(links.begin(), links.end(), [&](const LinkDefinition& link) {
    return link.length != links.front().length || link.mass != links.front().mass ||
           link.inertia != links.front().inertia;
  });
  values.gravity = scene.arm.definition.gravity;
  if (scene.arm.torqueLimit) values.torqueLimit = firstGain(*scene.arm.torqueLimit);
  if (scene.arm.speedLimit) values.speedLimit = firstGain(*scene.arm.speedLimit);
  const auto eachJoint = [&](const std::optional<GainValue>& limit) {
    std::vector<double> each;
    if (const double* every = limit ? std::get_if<double>(&*limit) : nullptr)
      each.assign(links.size(), *every);
    else if (limit)
      each = std::get<std::vector<double>>(*limit);
    return each;
  };
  values.torqueLimits = eachJoint(scene.arm.torqueLimit);
  values.speedLimits = eachJoint(scene.arm.speedLimit);
  values.torqueFraction = scene.timing.torqueFraction;
  return values;
}

PropertiesPresenter::PropertiesPresenter(SceneDocument* document, widgets::PropertiesPanel* panel,
                                         const widgets::WorkspaceView* workspace, QObject* parent)
    : QObject(parent), document_(document), panel_(panel), workspace_(workspace),
      controllers_(new QActionGroup(this)), fastestTiming_(new QAction(tr("&Fastest timing"), this)) {
  fastestTiming_->setStatusTip(tr("Time the path as fast as the motors' torque and speed limits allow "
                                  "(Properties ▸ Arm ▸ Torque limit; Timing ▸ Torque fraction f)"));
  connect(fastestTiming_, &QAction::triggered, this, [this] {
    if (document_->scene().timing.profile != TimingProfile::TimeOptimal) edit(edit::SetTimingProfile{TimingProfile::TimeOptimal}, 0);
  });
  for (ControllerType type : kAllControllers) {
    auto* action = new QAction(controllerLabel(type), controllers_);
    action->setCheckable(true);
    action->setData(static_cast<int>(type));
    connect(action, &QAction::triggered, this, [this, type] { setController(type); });
  }
  connect(panel_, &widgets::PropertiesPanel::editRequested, this, &PropertiesPresenter::edit);
  connect(panel_, &widgets::PropertiesPanel::obstacleEdited, this,
          [this](int index, const Obstacle& before, const Obstacle& after) {
            const auto& obstacles = document_->scene().obstacles;
            if (index < 0 || index >= static_cast<int>(obstacles.size())) return;
            document_->undoStack()->push(new ObstacleEditCommand(
                document_, index, obstacles[static_cast<std::size_t>(index)], after,
                classifyObstacleEdit(before, after), 0));
          });
  connect(panel_, &widgets::PropertiesPanel::waypointEdited, this,
          [this](int k, const Posture&, const Posture& after) {
            const auto& waypoints = document_->scene().path.waypoints;
            if (k < 0 || k >= static_cast<int>(waypoints.size())) return;
            document_->undoStack()->push(new WaypointMoveCommand(
                document_, k, waypoints[static_cast<std::size_t>(k)], after, 0));
          });
}

void PropertiesPresenter::showScene() {
  const Scene& scene = document_->scene();
  const int obstacle = workspace_->selectedObstacle();
  if (obstacle >= static_cast<int>(scene.obstacles.size()))
    panel_->clearObstacle();
  else if (obstacle >= 0)
    panel_->setObstacle(obstacle, scene.obstacles[static_cast<std::size_t>(obstacle)]);
  panel_->setValues(propertiesOf(scene));
  for (QAction* action : controllers_->actions())
    action->setChecked(action->data().toInt() == static_cast<int>(scene.controller.type));
}

void PropertiesPresenter::showObstacle(int index) {
  const auto& obstacles = document_->scene().obstacles;
  if (index >= 0 && index < static_cast<int>(obstacles.size()))
    panel_->setObstacle(index, obstacles[static_cast<std::size_t>(index)]);
  else
    panel_->clearObstacle();
}

void PropertiesPresenter::showWaypoint(int k) {
  const auto& waypoints = document_->scene().path.waypoints;
  if (k >= 0 && k < static_cast<int>(waypoints.size()))
    panel_->setWaypoint(k, waypoints[static_cast<std::size_t>(k)]);
  else
    panel_->clearWaypoint();
}

void PropertiesPresenter::showResult(const SimulationResult& result) {
  const SimulationRun& own = result.runs.front();
  panel_->setSpectralRadius(own.spectralRadius, own.dt, result.scene.timing.duration);
}

void PropertiesPresenter::setController(ControllerType type) {
  if (document_->scene().controller.type == type) return;
  edit(edit::SetControllerType{type}, 0);
}

void PropertiesPresenter::setTimeStep(double dt) { edit(edit::SetTimeStep{dt}, 0); }

void PropertiesPresenter::edit(const SceneEdit& change, int mergeKey) {
  Result<QUndoCommand*> command = SceneEditCommand::create(document_, change, mergeKey);
  if (!command) {
    emit message(tr("Not changed: %1").arg(QString::fromStdString(command.error())));
    panel_->setValues(propertiesOf(document_->scene()));
    return;
  }
  document_->undoStack()->push(*command);
}

}  // namespace posturelab::gui
