// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The stability estimate (engine/sim/stability_estimate.hpp) of a whole scene, without running
/// it: the same problem simulate() sets up before its first step — the plant model
/// (Scene::plantArmModel) and the controller's model, linearized at the path's start
/// (q_d, q̇_d, q̈_d at t = 0), the scene's gains, integrator and substeps, the controller period dt/k (k = 1 on
/// the rigid plant, ⌈dt / kBox2dControlPeriod⌉ on Box2D, which steps semi-implicit Euler).
/// Its spectral radius equals the `spectral_radius` of that run's summary.

#include <optional>

#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/sim/stability_estimate.hpp"

namespace posturelab {

/// The problem both pose at a run's start: the plant and controller models, the scene's gains,
/// integrator (semi-implicit Euler on Box2D, which is how it steps) and substeps, the controller
/// period h = dt/k [s], linearized about the desired state `start` (q_d, q̇_d, q̈_d at t = 0).
/// The models are referred to, not copied: they must outlive the problem.
StabilityProblem startStabilityProblem(const Scene& scene, const ArmModel& plantModel, const ArmModel& controllerModel,
                                       const ControllerSettings& gains, ControllerType controller, PlantType plant,
                                       double controlPeriod, const DesiredState& start);

/// ρ of the scene's sampled closed loop under `controller` at the start posture; `plant`
/// overrides the scene's `simulation.plant`. Fails on an invalid scene or an arm larger than
/// kMaxStabilityEstimateLinks (the message says so).
Result<StabilityEstimate> estimateSceneStability(const Scene& scene, ControllerType controller,
                                                 std::optional<PlantType> plant = std::nullopt);

}  // namespace posturelab
