// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one entry point for running a scene (posturelab-cli run and sweeps, the workbench's
/// simulation runner, the Python module): the scene's collision World is built once and shared (every trace row's
/// `collision` column comes from the actual arm against it), then the controllers are
/// simulated on up to `threads` threads at once (each run is independent: its own plant,
/// Box2D world and collision workspace; the shared World is only read), with one progress
/// count over all of them. The runs come back in the order asked and are the same numbers as
/// one after another. With a RunSceneCache (engine/run/run_scene_cache.hpp) what the scene
/// shares with the previous call is reused instead of recomputed.
///
/// Box2D keeps a few global statistics counters (b2_gjkCalls, b2_gjkIters, b2_gjkMaxIters in
/// b2Distance, b2_toi* in b2TimeOfImpact) that it only ever increments and never reads: two
/// worlds stepping at once may lose counts there and nothing else; every other piece of Box2D
/// state lives in the b2World each plant owns.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "posturelab/core/run_control.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/sim/run_memory.hpp"
#include "posturelab/run/run_scene_cache.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab {

/// How to run the scene, beyond what it says. Everything is optional.
struct RunSceneOptions {
  /// Override the scene's `simulation.plant` (SimulationOptions::plantType).
  std::optional<PlantType> plantType;
  /// Cancel: checked once per control step; when set, the runs in progress stop (status
  /// cancelled) and no further controller is started. Progress: (control steps done, total)
  /// over all controllers together; never from two threads at once.
  RunControl control;
  /// Controllers simulated at once (≥ 1; 0: one per available core). The results do not
  /// depend on it.
  int threads = 0;
  /// Reuse what an earlier call with this cache computed (null: compute everything). Not owned.
  RunSceneCache* cache = nullptr;
  /// With a cache: replay kept motions and keep new ones (a workbench edit that moves only an
  /// obstacle replays the runs); false takes only the World and the feedforward table from
  /// the cache (a sweep, whose points change the motion: keeping each would copy every trace).
  bool reuseMotions = true;
  /// Samples of the stability estimate along the path (SimulationOptions::pathStabilitySamples);
  /// 0: only the start's estimate (a sweep's rows have only that).
  int pathStabilitySamples = kPathStabilitySamples;
  /// Memory budget of all runs together (each keeps its trace) [bytes]: a controller whose run
  /// would not fit what is left is not started and listed in `failures` with the estimate
  /// (engine/sim/run_memory.hpp). A std::bad_alloc in a run becomes a failure too.
  std::uint64_t memoryLimit = kDefaultMemoryLimit;
  /// Stream each run's trace (SimulationOptions::traceSink): the sink of the c-th controller
  /// asked (0-based), or null to keep that run's trace in memory. The budget then counts one
  /// block of rows per streamed run (TraceStorage::Streamed).
  std::function<TraceSink*(std::size_t controller)> traceSink;
};

/// A controller that could not run (nothing simulated), with the engine's one-line reason.
struct ControllerFailure {
  ControllerType controller = ControllerType::Feedforward;
  std::string reason;
  FailureKind kind = FailureKind::InvalidInput;  ///< Memory when it did not fit the budget
};

/// Everything one runScene produces.
struct SceneRuns {
  /// The scene's collision world, built once; null when the scene has no obstacles (no
  /// collision checks). Immutable and shareable (each thread queries with its own workspace).
  std::shared_ptr<const World> world;
  /// One run per controller that ran, in the order asked (runs[k].controller says which).
  std::vector<SimulationRun> runs;
  /// With a cache: per run, the id of the kept motion it was replayed from or kept as
  /// (RunSceneCache::Motion::id; 0: not kept). Two runs with the same non-zero id have the
  /// same motion — every column but the contact ones. Empty without a cache.
  std::vector<std::uint64_t> motionIds;
  /// Controllers that could not run, in the order asked.
  std::vector<ControllerFailure> failures;
};

/// Runs `scene` under each of `controllers`. Fails (nothing run) when the scene has obstacles
/// and its collision World cannot be built: the World's message. A controller whose
/// simulate() fails is listed in `failures` and the others still run. When all runs together
/// would exceed the memory budget, or the traces are streamed (traceSink), they run one after
/// another in the order asked.
Result<SceneRuns> runScene(const Scene& scene, std::span<const ControllerType> controllers,
                           const RunSceneOptions& options = {});

/// runScene for one controller: its run, or the one-line reason it did not run (the World's
/// message, the controller's failure, or that it was cancelled before it started).
Result<SimulationRun> runScene(const Scene& scene, ControllerType controller, const RunSceneOptions& options = {});

}  // namespace posturelab
