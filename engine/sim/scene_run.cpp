// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/scene_run.hpp"

#include "engine/sim/run_scene.hpp"

namespace posturelab {

Result<SimulationRun> simulateAmongObstacles(const Scene& scene, ControllerType controller,
                                             SimulationOptions options) {
  if (options.collisions != nullptr) return simulate(scene, controller, options);
  // The command line's path: runScene builds the scene's World and watches every row.
  RunSceneOptions run;
  run.plantType = options.plantType;
  run.cancel = options.cancel;
  run.progress = options.progress;
  const ControllerType controllers[] = {controller};
  auto runs = runScene(scene, controllers, run);
  if (!runs) return fail(runs.error());
  if (!runs->failures.empty()) return fail(runs->failures.front().reason);
  if (runs->runs.empty()) return fail("cancelled before the run started");
  return std::move(runs->runs.front());
}

}  // namespace posturelab
