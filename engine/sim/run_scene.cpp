// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/run_scene.hpp"

#include <utility>

#include "engine/world/world_collision_monitor.hpp"

namespace posturelab {

Result<SceneRuns> runScene(const Scene& scene, std::span<const ControllerType> controllers,
                           const RunSceneOptions& options) {
  SceneRuns result;
  std::vector<std::string> names;
  if (!scene.obstacles.empty()) {
    Result<World> world = World::fromScene(scene);
    if (!world) return fail(world.error());
    result.world = std::make_shared<const World>(std::move(world).value());
    names.reserve(scene.obstacles.size());
    for (const Obstacle& obstacle : scene.obstacles) names.push_back(obstacle.name);
  }
  const int stepsPerRun = controlSteps(scene);
  const int total = stepsPerRun * static_cast<int>(controllers.size());
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    if (options.cancel != nullptr && options.cancel->load()) break;
    // One monitor per run: it owns a workspace; the World itself is shared (a cheap handle).
    std::optional<WorldCollisionMonitor> monitor;
    if (result.world) monitor.emplace(*result.world, names);
    SimulationOptions run;
    run.plantType = options.plantType;
    run.cancel = options.cancel;
    run.collisions = monitor ? &*monitor : nullptr;
    if (options.progress) {
      const int offset = static_cast<int>(c) * stepsPerRun;
      run.progress = [&options, offset, total](int step, int) { options.progress(offset + step, total); };
    }
    Result<SimulationRun> simulated = simulate(scene, controllers[c], run);
    if (!simulated) {
      result.failures.push_back({controllers[c], simulated.error()});
      continue;
    }
    result.runs.push_back(std::move(simulated).value());
  }
  return result;
}

}  // namespace posturelab
