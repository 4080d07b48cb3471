// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/run/run_scene_cache.hpp"

#include <utility>

#include "posturelab/run/collision_replay.hpp"

namespace posturelab {
namespace {

/// What the World is built from: the arm and the obstacles (World::fromScene), nothing else.
Scene worldKey(const Scene& scene) {
  Scene key;
  key.arm = scene.arm;
  key.obstacles = scene.obstacles;
  return key;
}

/// What a run's motion is computed from when the obstacles are only watched: all but them.
Scene motionKey(const Scene& scene) {
  Scene key = scene;
  key.name.clear();
  key.obstacles.clear();
  return key;
}

/// What the feedforward table is computed from: the arm, the path, the timing and dt.
Scene tableKey(const Scene& scene) {
  Scene key;
  key.arm = scene.arm;
  key.path = scene.path;
  key.timing = scene.timing;
  key.simulation = scene.simulation;
  return key;
}

}  // namespace

std::shared_ptr<const FeedforwardTable> RunSceneCache::table(const Scene& scene, const TimeScaling& timing) {
  Scene key = tableKey(scene);
  {
    const std::lock_guard lock(mutex_);
    if (tableKey_ && *tableKey_ == key) return table_;
  }
  auto model = scene.armModel();
  if (!model) return nullptr;
  auto built = std::make_shared<const FeedforwardTable>(*model, makeDesiredTrajectory(scene, timing), scene.simulation.dt,
                                                        controlSteps(scene));
  ++tablesBuilt_;
  const std::lock_guard lock(mutex_);
  tableKey_ = std::move(key);
  table_ = built;
  return built;
}

Result<std::shared_ptr<const World>> RunSceneCache::world(const Scene& scene) {
  if (scene.obstacles.empty()) return std::shared_ptr<const World>();
  Scene key = worldKey(scene);
  {
    const std::lock_guard lock(mutex_);
    if (worldKey_ && *worldKey_ == key) return world_;
  }
  Result<World> built = World::fromScene(scene);
  ++worldsBuilt_;
  if (!built) return built.failure();
  auto shared = std::make_shared<const World>(std::move(built).value());
  const std::lock_guard lock(mutex_);
  worldKey_ = std::move(key);
  world_ = shared;
  return shared;
}

RunSceneCache::Motion RunSceneCache::motion(const Scene& scene, ControllerType controller, PlantType plant) const {
  const Scene key = motionKey(scene);
  const std::lock_guard lock(mutex_);
  for (const KeptMotion& kept : motions_)
    if (kept.controller == controller && kept.plant == plant && kept.scene == key) return kept.motion;
  return {};
}

std::uint64_t RunSceneCache::keepMotion(const Scene& scene, ControllerType controller, PlantType plant,
                                        const SimulationRun& run) {
  auto copy = std::make_shared<const SimulationRun>(run);
  auto joints = std::make_shared<const Eigen::Matrix2Xd>(rowJointPositions(run.trace, scene.linkLengths(), scene.arm.base));
  Scene key = motionKey(scene);
  const std::lock_guard lock(mutex_);
  const std::uint64_t id = nextId_++;
  // One motion per controller and plant: the newest scene's.
  for (KeptMotion& kept : motions_) {
    if (kept.controller == controller && kept.plant == plant) {
      kept.scene = std::move(key);
      kept.motion = {std::move(copy), id, std::move(joints)};
      return id;
    }
  }
  motions_.push_back({std::move(key), controller, plant, {std::move(copy), id, std::move(joints)}});
  return id;
}

}  // namespace posturelab
