// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One run of a scene as `posturelab-cli run` does it: simulate() with the scene's obstacles
/// watched by a WorldCollisionMonitor (every trace row's `collision` column, status collision
/// when the arm touched one). The Python module and the sweeps run scenes through this, so
/// that their numbers are the command line's.

#include "engine/core/result.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/simulation.hpp"

namespace posturelab {

/// simulate(scene, controller, options) with options.collisions set to a monitor of the
/// scene's obstacles when it has any and the caller gave none. Fails (nothing run) as
/// simulate() does, or when the obstacles cannot be built into a world (naming the obstacle).
Result<SimulationRun> simulateAmongObstacles(const Scene& scene, ControllerType controller,
                                             SimulationOptions options = {});

}  // namespace posturelab
