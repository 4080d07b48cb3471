// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/run/run_scene.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <new>
#include <optional>
#include <thread>
#include <utility>

#include "posturelab/run/collision_replay.hpp"
#include "posturelab/run/scene_plant.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "posturelab/world/world_collision_monitor.hpp"

namespace posturelab {
namespace {

/// What one controller's slot ends with: a run, a failure, or neither (not started: cancelled).
struct ControllerSlot {
  std::optional<SimulationRun> run;
  std::optional<Failure> failure;
  std::uint64_t motionId = 0;  ///< RunSceneCache::Motion::id of the run (0: not kept)
};

/// Progress over all controllers: each reports its own step count; the sum goes to the caller
/// under a lock, never decreasing.
class SharedProgress {
 public:
  SharedProgress(const RunControl& control, std::size_t controllers, long long total)
      : control_(control), done_(controllers, 0), total_(total) {}
  void update(std::size_t controller, long long steps) {
    if (!control_.progress) return;
    const std::lock_guard lock(mutex_);
    done_[controller] = std::max(done_[controller], steps);
    long long sum = 0;
    for (long long d : done_) sum += d;
    if (sum < reported_) return;
    reported_ = sum;
    control_.report(sum, total_);
  }

 private:
  const RunControl& control_;
  std::mutex mutex_;
  std::vector<long long> done_;
  long long total_ = 0;
  long long reported_ = 0;
};

}  // namespace

Result<SceneRuns> runScene(const Scene& scene, std::span<const ControllerType> controllers,
                           const RunSceneOptions& options) {
  SceneRuns result;
  std::vector<std::string> names;
  if (!scene.obstacles.empty()) {
    if (options.cache != nullptr) {
      auto world = options.cache->world(scene);
      if (!world) return world.failure();
      result.world = std::move(world).value();
    } else {
      Result<World> world = World::fromScene(scene);
      if (!world) return world.failure();
      result.world = std::make_shared<const World>(std::move(world).value());
    }
    names.reserve(scene.obstacles.size());
    for (const Obstacle& obstacle : scene.obstacles) names.push_back(obstacle.name);
  }
  const int stepsPerRun = controlSteps(scene);
  const std::size_t count = controllers.size();
  const int total = stepsPerRun * static_cast<int>(count);
  const PlantType plantType = options.plantType.value_or(scene.simulation.plant);
  // Which controllers replay a kept motion against this scene's obstacles (none without a cache).
  std::vector<RunSceneCache::Motion> kept(count);
  const bool reuseMotions = options.cache != nullptr && options.reuseMotions;
  bool anySimulated = !reuseMotions;
  for (std::size_t c = 0; c < count && reuseMotions; ++c) {
    kept[c] = options.cache->motion(scene, controllers[c], plantType);
    if (!kept[c].run || !motionIgnoresObstacles(*kept[c].run)) {
      kept[c] = {};
      anySimulated = true;
    }
  }
  // The timing is the same for every controller: a time-optimal path is retimed once, here,
  // for the table and every run (a scene that cannot be retimed leaves it to each run, which
  // fails with the reason).
  std::optional<TimeScaling> timing;
  if (anySimulated && validateScene(scene))
    if (auto resolved = sceneTimeScaling(scene)) timing = std::move(resolved).value();
  // The path is the same for every controller: its rows (desired states, τ_ff) off-line, once
  // (with a cache, once for as long as the arm, path, timing and dt stay). One controller
  // without a cache evaluates them on-line instead: the same numbers and the same work, without
  // writing a table (0.6 MB on the paper arm, fresh pages in a one-shot process) to read it back.
  const bool shareTable = count > 1 || options.cache != nullptr;
  std::shared_ptr<const FeedforwardTable> table;
  if (shareTable && timing && FeedforwardTable::bytes(scene.links(), stepsPerRun) <= kAutomaticTableBytes) {
    if (options.cache != nullptr) {
      table = options.cache->table(scene, *timing);
    } else if (auto model = scene.armModel()) {
      table = std::make_shared<const FeedforwardTable>(*model, makeDesiredTrajectory(scene, *timing), scene.simulation.dt,
                                                       stepsPerRun);
    }
  }
  const std::uint64_t perRun = estimateRunMemory(scene).total();
  SharedProgress progress(options.control, count, total);
  std::vector<ControllerSlot> slots(count);

  const Eigen::VectorXd lengths = scene.linkLengths();
  // Controller c, given the budget left for it: a replayed motion, a simulated run or a failure.
  auto runOne = [&](std::size_t c, std::uint64_t budget, TraceSink* sink) {
    ControllerSlot& slot = slots[c];
    // One monitor per run: it owns a workspace; the World itself is shared (a cheap handle).
    std::optional<WorldCollisionMonitor> monitor;
    if (result.world) monitor.emplace(*result.world, names);
    CollisionMonitor* watching = monitor ? &*monitor : nullptr;
    // This controller's part of the work: the caller's cancel flag, its steps into the sum.
    RunControl part{options.control.cancel, {}};
    if (options.control.progress) part.progress = [&progress, c](long long step, long long) { progress.update(c, step); };
    if (kept[c].run && sink == nullptr) {
      // Cancelled part-way: nothing is kept, as for a controller that never started.
      slot.run = replayCollisions(*kept[c].run, lengths, scene.arm.base, watching, part,
                                  kept[c].joints.get());
      if (slot.run) {
        options.cache->countReplayed();
        slot.motionId = kept[c].id;
      }
      return;
    }
    SimulationOptions run;
    run.plantType = options.plantType;
    run.makePlant = makeScenePlant;
    run.control = part;
    run.collisions = watching;
    run.feedforwardTable = table.get();
    run.timing = timing ? &*timing : nullptr;
    run.automaticTable = shareTable;
    run.traceSink = sink;
    run.memoryLimit = budget;
    run.pathStabilitySamples = options.pathStabilitySamples;
    try {
      Result<SimulationRun> simulated = simulate(scene, controllers[c], run);
      if (!simulated) {
        slot.failure = simulated.failure();
        return;
      }
      if (options.cache != nullptr) {
        options.cache->countSimulated();
        if (reuseMotions && sink == nullptr && motionIgnoresObstacles(*simulated) &&
            perRun <= RunSceneCache::kMaxCachedRunBytes)
          slot.motionId = options.cache->keepMotion(scene, controllers[c], plantType, *simulated);
      }
      slot.run = std::move(simulated).value();
    } catch (const std::bad_alloc&) {
      // The estimate is generous, but the machine may have less than the budget free.
      const auto storage = sink != nullptr ? TraceStorage::Streamed : TraceStorage::Memory;
      slot.failure = fail(FailureKind::Memory, "out of memory while simulating (the run needs ≈ " +
                                                   formatBytes(estimateRunMemory(scene, 1, storage).total()) +
                                                   "): use a larger dt, a shorter duration or fewer links");
    }
  };
  const auto cancelled = [&options] { return options.control.cancelled(); };

  const std::uint64_t allRuns = perRun * static_cast<std::uint64_t>(count);
  const bool allFit = count == 0 || (perRun > 0 && allRuns / count == perRun && allRuns <= options.memoryLimit);
  // The cores are asked only when there is a choice (glibc reads /sys for it: 2 % of a sweep's
  // run of the paper scene when asked for every point).
  const auto cores = [] { return static_cast<std::size_t>(std::max(1u, std::thread::hardware_concurrency())); };
  const std::size_t threads =
      count <= 1 ? count : std::min<std::size_t>(count, options.threads > 0 ? static_cast<std::size_t>(options.threads) : cores());
  if (allFit && threads > 1 && !options.traceSink) {
    // Every run fits: run c gets the budget the sequential order would leave it.
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (;;) {
        if (cancelled()) return;
        const std::size_t c = next.fetch_add(1);
        if (c >= count) return;
        runOne(c, options.memoryLimit - perRun * c, nullptr);
      }
    };
    std::vector<std::thread> helpers;
    helpers.reserve(threads - 1);
    for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
    for (std::thread& helper : helpers) helper.join();
  } else {
    // One after another: streamed traces (each sink is asked for in order, as it is used) or a
    // budget that decides in the order asked.
    std::uint64_t budget = options.memoryLimit;
    for (std::size_t c = 0; c < count; ++c) {
      if (cancelled()) break;
      TraceSink* const sink = options.traceSink ? options.traceSink(c) : nullptr;
      const TraceStorage storage = sink != nullptr ? TraceStorage::Streamed : TraceStorage::Memory;
      const std::uint64_t thisRun = estimateRunMemory(scene, 1, storage).total();
      if (thisRun > budget) {
        const auto fits = checkRunMemory(estimateRunMemory(scene, static_cast<int>(c) + 1, storage), options.memoryLimit);
        slots[c].failure = fits ? fail(FailureKind::Memory, "out of memory budget") : fits.failure();
        continue;
      }
      runOne(c, budget, sink);
      if (slots[c].run) budget -= std::min(budget, thisRun);
    }
  }
  for (std::size_t c = 0; c < count; ++c) {
    if (slots[c].run) {
      result.runs.push_back(std::move(*slots[c].run));
      if (options.cache != nullptr) result.motionIds.push_back(slots[c].motionId);
    }
    if (slots[c].failure)
      result.failures.push_back({controllers[c], std::move(slots[c].failure->message), slots[c].failure->kind});
  }
  return result;
}

Result<SimulationRun> runScene(const Scene& scene, ControllerType controller, const RunSceneOptions& options) {
  const ControllerType controllers[] = {controller};
  auto runs = runScene(scene, controllers, options);
  if (!runs) return runs.failure();
  if (!runs->failures.empty()) return fail(runs->failures.front().kind, runs->failures.front().reason);
  if (runs->runs.empty()) return fail(FailureKind::Cancelled, "cancelled before the run started");
  return std::move(runs->runs.front());
}

}  // namespace posturelab
