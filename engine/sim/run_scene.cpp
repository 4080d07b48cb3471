// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/run_scene.hpp"

#include <algorithm>
#include <new>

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
  // The path is the same for every controller: its rows (desired states, τ_ff) off-line, once.
  std::optional<FeedforwardTable> table;
  if (validateScene(scene) && FeedforwardTable::bytes(scene.links(), stepsPerRun) <= kAutomaticTableBytes)
    if (auto model = scene.armModel())
      table.emplace(*model, makeDesiredTrajectory(scene), scene.simulation.dt, stepsPerRun);
  const int total = stepsPerRun * static_cast<int>(controllers.size());
  std::uint64_t budget = options.memoryLimit;
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    if (options.cancel != nullptr && options.cancel->load()) break;
    TraceSink* const sink = options.traceSink ? options.traceSink(c) : nullptr;
    const TraceStorage storage = sink != nullptr ? TraceStorage::Streamed : TraceStorage::Memory;
    const std::uint64_t perRun = estimateRunMemory(scene, 1, storage).total();
    if (perRun > budget) {
      const auto fits = checkRunMemory(estimateRunMemory(scene, static_cast<int>(c) + 1, storage), options.memoryLimit);
      result.failures.push_back({controllers[c], fits ? "out of memory budget" : fits.error()});
      continue;
    }
    // One monitor per run: it owns a workspace; the World itself is shared (a cheap handle).
    std::optional<WorldCollisionMonitor> monitor;
    if (result.world) monitor.emplace(*result.world, names);
    SimulationOptions run;
    run.plantType = options.plantType;
    run.cancel = options.cancel;
    run.collisions = monitor ? &*monitor : nullptr;
    run.feedforwardTable = table ? &*table : nullptr;
    run.traceSink = sink;
    if (options.progress) {
      const int offset = static_cast<int>(c) * stepsPerRun;
      run.progress = [&options, offset, total](int step, int) { options.progress(offset + step, total); };
    }
    run.memoryLimit = budget;
    try {
      Result<SimulationRun> simulated = simulate(scene, controllers[c], run);
      if (!simulated) {
        result.failures.push_back({controllers[c], simulated.error()});
        continue;
      }
      result.runs.push_back(std::move(simulated).value());
      budget -= std::min(budget, perRun);
    } catch (const std::bad_alloc&) {
      // The estimate is generous, but the machine may have less than the budget free.
      result.failures.push_back({controllers[c], "out of memory while simulating (the run needs ≈ " +
                                                     formatBytes(perRun) + "): use a larger dt, a shorter duration or fewer links"});
    }
  }
  return result;
}

}  // namespace posturelab
