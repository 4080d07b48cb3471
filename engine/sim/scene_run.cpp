// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/scene_run.hpp"

#include <optional>

#include "engine/world/world_collision_monitor.hpp"

namespace posturelab {

Result<SimulationRun> simulateAmongObstacles(const Scene& scene, ControllerType controller,
                                             SimulationOptions options) {
  std::optional<WorldCollisionMonitor> monitor;
  if (options.collisions == nullptr && !scene.obstacles.empty()) {
    auto made = WorldCollisionMonitor::fromScene(scene);
    if (!made) return fail(made.error());
    monitor.emplace(std::move(made.value()));
    options.collisions = &*monitor;
  }
  return simulate(scene, controller, options);
}

}  // namespace posturelab
