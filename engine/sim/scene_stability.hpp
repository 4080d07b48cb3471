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

#include "engine/core/result.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/simulation_settings.hpp"
#include "engine/sim/stability_estimate.hpp"

namespace posturelab {

/// ρ of the scene's sampled closed loop under `controller` at the start posture; `plant`
/// overrides the scene's `simulation.plant`. Fails on an invalid scene or an arm larger than
/// kMaxStabilityEstimateLinks (the message says so).
Result<StabilityEstimate> estimateSceneStability(const Scene& scene, ControllerType controller,
                                                 std::optional<PlantType> plant = std::nullopt);

}  // namespace posturelab
