// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/scene_stability.hpp"

#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/model/scene_models.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {

StabilityProblem startStabilityProblem(const Scene& scene, const ArmModel& plantModel, const ArmModel& controllerModel,
                                       const ControllerSettings& gains, ControllerType controller, PlantType plant,
                                       double controlPeriod, const DesiredState& start) {
  StabilityProblem problem;
  problem.plant = &plantModel;
  problem.controller = &controllerModel;
  problem.posture = start.q;
  problem.type = controller;
  problem.kp = gains.kp;
  problem.kv = gains.kv;
  problem.dt = controlPeriod;
  // Box2D steps semi-implicit Euler (velocity first), whatever the scene's integrator says.
  problem.integrator = plant == PlantType::Box2d ? IntegratorType::SemiImplicitEuler : scene.simulation.integrator;
  problem.substeps = scene.simulation.substeps;
  // At the start the desired trajectory is at rest (q̇_d = 0) with its first acceleration.
  problem.velocity = start.qd;
  problem.acceleration = start.qdd;
  return problem;
}

Result<StabilityEstimate> estimateSceneStability(const Scene& scene, ControllerType controller,
                                                 std::optional<PlantType> plant) {
  if (auto valid = validateScene(scene); !valid) return valid.failure();
  auto models = buildSceneModels(scene);
  if (!models) return models.failure();
  const PlantType type = plant.value_or(scene.simulation.plant);
  const double dt = scene.simulation.dt;
  DesiredState desired(scene.links());
  makeDesiredTrajectory(scene).evaluate(0.0, desired);
  return estimateStability(startStabilityProblem(scene, models->plant, models->controller, models->gains, controller, type,
                                                 dt / automaticControlSubsteps(type, dt), desired));
}

}  // namespace posturelab
