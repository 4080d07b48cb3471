// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/batch/sweep_runner.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "posturelab/run/run_scene.hpp"
#include "posturelab/run/run_scene_cache.hpp"
#include "posturelab/sim/discarding_trace_sink.hpp"
#include "posturelab/world/box2d_plant.hpp"

namespace posturelab {
namespace {

/// What a grid point needs beyond the file reader's checks: its world (built once for the
/// points that share the arm and obstacles, kept in `shared`) and its Box2D plant.
Result<std::monostate> checkRunnable(const SweepGrid& grid, long long point, RunSceneCache& shared) {
  auto scene = grid.sceneAt(point);
  if (!scene) return scene.failure();
  const auto failure = [&](const std::string& reason) {
    std::string where;
    const auto labels = grid.valueLabels(point);
    for (std::size_t a = 0; a < labels.size(); ++a)
      where += (a ? ", " : "") + grid.definition().axes[a].pointer + " = " + labels[a];
    return fail("grid point " + std::to_string(point) + " (" + where + "): " + reason);
  };
  if (auto world = shared.world(*scene); !world) return failure(world.error());
  if (grid.definition().plant.value_or(scene->simulation.plant) == PlantType::Box2d) {
    if (auto plant = makeBox2dPlant(*scene); !plant) return failure(plant.error());
  }
  return std::monostate{};
}

SweepRow rowOf(const SweepGrid& grid, long long run, const SimulationRun& result) {
  SweepRow row;
  row.run = run;
  row.values = grid.valueLabels(grid.pointOfRun(run));
  row.controller = result.controller;
  row.plant = std::string(toString(result.plant));
  row.status = result.outcome.status;
  row.steps = result.steps;
  row.summary = result.summary;
  row.spectralRadius = result.spectralRadius;
  row.simSeconds = result.simSeconds;
  return row;
}

}  // namespace

int sweepWorkers(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

Result<SweepRunResult> runSweep(const SweepGrid& grid, const SweepRunOptions& options) {
  // Box2D's world is needed only for obstacles or the Box2D plant; one check per point.
  bool needsWorld = false;
  for (long long p = 0; p < grid.points() && !needsWorld; ++p) {
    auto scene = grid.sceneAt(p);
    if (!scene) return scene.failure();
    needsWorld = !scene->obstacles.empty() ||
                 grid.definition().plant.value_or(scene->simulation.plant) == PlantType::Box2d;
  }
  // One cache for the checks and every worker (thread-safe): a gain sweep builds one World and one table.
  RunSceneCache shared;
  if (needsWorld) {
    for (long long p = 0; p < grid.points(); ++p)
      if (auto ok = checkRunnable(grid, p, shared); !ok) return ok.failure();
  }

  const std::vector<long long> runs = grid.shardRuns(options.shard);
  const auto total = static_cast<long long>(runs.size());
  std::vector<std::optional<SweepRow>> rows(runs.size());
  std::atomic<long long> next{0};
  std::atomic<long long> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  std::string failure;
  int running = 0;

  const auto cancelled = [&] { return options.control.cancelled(); };
  const auto worker = [&] {
    // What consecutive points share comes from `shared` (a gain sweep builds one World and one
    // feedforward table); nothing of a run is kept, and a row has the start's spectral radius
    // only, so the path's stability samples are not taken.
    RunSceneOptions simulation;
    simulation.plantType = grid.definition().plant;
    simulation.control.cancel = options.control.cancel;
    simulation.cache = &shared;
    simulation.reuseMotions = false;
    simulation.pathStabilitySamples = 0;
    // A row is the run's summary: without onRun (which may write the trace) the run streams
    // into a sink that keeps no rows, the same summary without allocating and zeroing a trace
    // per grid point (engine/sim/discarding_trace_sink.hpp).
    DiscardingTraceSink discard;
    if (!options.onRun) simulation.traceSink = [&discard](std::size_t) -> TraceSink* { return &discard; };
    while (!stop.load() && !cancelled()) {
      const long long slot = next.fetch_add(1);
      if (slot >= total) break;
      const long long run = runs[static_cast<std::size_t>(slot)];
      auto scene = grid.sceneAt(grid.pointOfRun(run));
      auto result = scene ? runScene(*scene, grid.controllerOfRun(run), simulation)
                          : Result<SimulationRun>(scene.failure());
      std::string error;
      if (!result && result.errorKind() == FailureKind::Cancelled) {
        break;  // cancelled before this run started: not a row, not a failure
      } else if (!result) {
        error = "run " + std::to_string(run) + ": " + result.error();
      } else if (result->outcome.status == RunStatus::Cancelled) {
        break;  // not a row: the sweep was cancelled during this run
      } else if (options.onRun) {
        if (auto written = options.onRun(run, *result); !written) error = written.error();
      }
      if (!error.empty()) {
        std::lock_guard lock(mutex);
        if (failure.empty()) failure = error;
        stop = true;
        break;
      }
      rows[static_cast<std::size_t>(slot)] = rowOf(grid, run, *result);
      done.fetch_add(1);
    }
    std::lock_guard lock(mutex);
    --running;
    finished.notify_all();
  };

  const int workers = static_cast<int>(std::min<long long>(sweepWorkers(options.jobs), std::max(1LL, total)));
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  running = workers;
  for (int w = 0; w < workers; ++w) threads.emplace_back(worker);
  {
    std::unique_lock lock(mutex);
    const auto period = std::chrono::duration<double>(std::max(0.01, options.progressSeconds));
    while (running > 0) {
      finished.wait_for(lock, period, [&] { return running == 0; });
      if (running > 0 && options.control.progress) {
        lock.unlock();
        options.control.report(done.load(), total);
        lock.lock();
      }
    }
  }
  for (std::thread& thread : threads) thread.join();
  SweepRunResult result;
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!failure.empty()) return fail(failure);
  result.cancelled = cancelled();
  for (auto& row : rows)
    if (row) result.rows.push_back(std::move(*row));
  options.control.report(done.load(), total);
  return result;
}

}  // namespace posturelab
