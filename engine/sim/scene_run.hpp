// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One run of a scene under one controller as `posturelab-cli run` does it: through runScene
/// (engine/sim/run_scene.hpp), the scene's obstacles watched by a WorldCollisionMonitor (every
/// trace row's `collision` column, status collision when the arm touched one). The Python
/// module and the sweeps run scenes through this, so that their numbers are the command line's.

#include "engine/core/result.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/simulation.hpp"

namespace posturelab {

/// runScene(scene, {controller}) with the options' plant, cancel flag and progress (when the
/// caller gives its own options.collisions, simulate() with those options instead). Fails
/// (nothing run) as simulate() does, or when the obstacles cannot be built into a world.
Result<SimulationRun> simulateAmongObstacles(const Scene& scene, ControllerType controller,
                                             SimulationOptions options = {});

}  // namespace posturelab
