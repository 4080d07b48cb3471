// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/scene_stability.hpp"

#include <algorithm>
#include <cmath>

#include "engine/control/desired_trajectory.hpp"
#include "engine/sim/simulation.hpp"

namespace posturelab {

Result<StabilityEstimate> estimateSceneStability(const Scene& scene, ControllerType controller,
                                                 std::optional<PlantType> plant) {
  if (auto valid = validateScene(scene); !valid) return fail(valid.error());
  auto model = scene.armModel();
  if (!model) return fail(model.error());
  auto plantModel = scene.plantArmModel();
  if (!plantModel) return fail(plantModel.error());
  auto gains = scene.controllerSettings();
  if (!gains) return fail(gains.error());
  const bool box2d = plant.value_or(scene.simulation.plant) == PlantType::Box2d;
  const double dt = scene.simulation.dt;
  // k controller evaluations per control step, as simulate() chooses them automatically.
  const int controlSubsteps =
      box2d ? std::max(1, static_cast<int>(std::ceil(dt / kBox2dControlPeriod - 1e-9))) : 1;

  DesiredState desired(scene.links());
  makeDesiredTrajectory(scene).evaluate(0.0, desired);
  StabilityProblem problem;
  problem.plant = &plantModel.value();
  problem.controller = &model.value();
  problem.posture = desired.q;
  problem.type = controller;
  problem.kp = gains->kp;
  problem.kv = gains->kv;
  problem.dt = dt / controlSubsteps;
  problem.integrator = box2d ? IntegratorType::SemiImplicitEuler : scene.simulation.integrator;
  problem.substeps = scene.simulation.substeps;
  // At the start the desired trajectory is at rest (q̇_d = 0) with its first acceleration.
  problem.velocity = desired.qd;
  problem.acceleration = desired.qdd;
  return estimateStability(problem);
}

}  // namespace posturelab
