// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The runs of a command that shows whole runs (report, render): every controller's trace kept
/// in memory, refused up front when that would not fit the memory budget, and the exit status
/// of what ran (a run that diverged or was cancelled did not finish: exit 1, one line each).

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "posturelab/core/result.hpp"
#include "posturelab/run/run_scene.hpp"

namespace posturelab::cli {

/// Runs `scene` under `controllers` with their traces kept; fails (nothing run) when they would
/// not fit `memoryLimit` [bytes] (the message names `scenePath`), the world cannot be built or
/// a controller cannot run. `progress(done, total)` over the simulation.
Result<SceneRuns> runKeepingTraces(const Scene& scene, const std::vector<ControllerType>& controllers,
                                   std::uint64_t memoryLimit, const std::string& scenePath,
                                   const std::function<void(long long, long long)>& progress);

/// kExitOk when every run ended ok or in a collision; otherwise kExitFailure after one line per
/// unfinished run on `err`, "<program>: <controller>: <message>".
int unfinishedRunsExit(const std::vector<SimulationRun>& runs, const std::string& program, std::ostream& err);

}  // namespace posturelab::cli
