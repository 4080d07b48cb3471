// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one entry point both fronts call to run a scene (posturelab-cli run and the workbench's
/// simulation runner): the scene's collision World is built once and shared (every trace row's
/// `collision` column comes from the actual arm against it), then each controller is simulated
/// in the order asked, with one progress count over all of them.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/simulation_settings.hpp"
#include "engine/sim/run_memory.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/world/world.hpp"

namespace posturelab {

/// How to run the scene, beyond what it says. Everything is optional.
struct RunSceneOptions {
  /// Override the scene's `simulation.plant` (SimulationOptions::plantType).
  std::optional<PlantType> plantType;
  /// Checked once per control step; when it reads true the run in progress stops (status
  /// cancelled) and no further controller is started.
  const std::atomic<bool>* cancel = nullptr;
  /// Called with (control steps done, total) over all controllers together.
  std::function<void(int done, int total)> progress;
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
};

/// Everything one runScene produces.
struct SceneRuns {
  /// The scene's collision world, built once; null when the scene has no obstacles (no
  /// collision checks). Immutable and shareable (each thread queries with its own workspace).
  std::shared_ptr<const World> world;
  /// One run per controller that ran, in the order asked (runs[k].controller says which).
  std::vector<SimulationRun> runs;
  /// Controllers that could not run, in the order asked.
  std::vector<ControllerFailure> failures;
};

/// Runs `scene` under each of `controllers`. Fails (nothing run) when the scene has obstacles
/// and its collision World cannot be built: the World's message. A controller whose
/// simulate() fails is listed in `failures` and the others still run.
Result<SceneRuns> runScene(const Scene& scene, std::span<const ControllerType> controllers,
                           const RunSceneOptions& options = {});

}  // namespace posturelab
