// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A scene's time scaling z(t): the closed-form profiles as given, the time-optimal profile
/// retimed from the scene's arm, path and motor limits (engine/control/time_optimal_scaling.hpp).

#include "posturelab/control/time_optimal_scaling.hpp"
#include "posturelab/control/time_scaling.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {

/// arm.torque_limit, arm.speed_limit and timing.torque_fraction of a scene, resolved to n joints.
Result<MotorLimits> sceneMotorLimits(const Scene& scene);

/// The fastest timing of the scene's path within its limits, on `grid` intervals, with the
/// torque fraction `fraction` (the scene's timing.torque_fraction when nullopt). The model is
/// the controller's (the one the feedforward torque uses). `detail`: with the phase plane or not.
Result<TimeOptimalTiming> retimeScene(const Scene& scene, int grid = kDefaultRetimeGrid,
                                      std::optional<double> fraction = std::nullopt,
                                      RetimeDetail detail = RetimeDetail::Timing);

/// The scene's z(t): TimeScaling(profile, duration, accel_fraction), or for "time-optimal" the
/// retimed table (failing as retimeScene does).
Result<TimeScaling> sceneTimeScaling(const Scene& scene);

/// The scene with timing.duration set to the retimed T when its profile is time-optimal (the
/// scene unchanged otherwise): what every count of steps (controlSteps) and every clock reads.
Result<Scene> withResolvedTiming(const Scene& scene);

}  // namespace posturelab
