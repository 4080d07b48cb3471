// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Running a sweep's runs (all of them, or one shard's) on local worker threads. Each run is
/// the grid point's scene under its controller, as `posturelab-cli run` runs it
/// (runScene): a diverged or colliding run is a row with that status, not a
/// failure. Before the first run every grid point is checked further than SweepGrid::create
/// does (its obstacles build a world, its Box2D plant can be made), so a sweep either fails at
/// once, naming the point, or runs to the end. The rows do not depend on the number of workers.
/// What the grid points share is built once for the sweep (engine/run/run_scene_cache.hpp:
/// the collision World while the arm and obstacles stay, the feedforward table while the arm,
/// path, timing and simulation settings stay — a gain sweep builds each once), and the
/// stability estimate is taken at the start only (a row's spectral_radius): the runs handed to
/// onRun have no pathStability.

#include <functional>
#include <variant>
#include <vector>

#include "posturelab/core/run_control.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/batch/sweep_table.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {

/// How to run a sweep.
struct SweepRunOptions {
  int jobs = 0;              ///< worker threads; 0 = std::thread::hardware_concurrency()
  SweepShard shard;          ///< the runs r with r mod N = K − 1 (default: 1 of 1, all)
  /// Cancel: checked by every worker between runs and by each run once per control step.
  /// Progress: (runs done, runs of the shard) on the calling thread about every
  /// `progressSeconds` while the workers run, and once at the end; it may set *cancel.
  RunControl control;
  double progressSeconds = 0.5;
  /// Called on a worker thread after each run (e.g. to write its trace); must be thread-safe.
  /// A failure stops the sweep with that message.
  std::function<Result<std::monostate>(long long run, const SimulationRun& result)> onRun;
};

/// What a sweep produced.
struct SweepRunResult {
  std::vector<SweepRow> rows;  ///< the shard's runs in increasing run order (fewer when cancelled)
  bool cancelled = false;
  double wallSeconds = 0.0;    ///< wall time of the whole run phase [s]
};

/// The workers actually used for `requested` (0 = the cores, at least 1).
int sweepWorkers(int requested);

/// Checks every grid point, then runs the shard's runs. Fails on a grid point that cannot be
/// run (naming it) or an onRun failure; a cancelled sweep returns the rows finished so far.
Result<SweepRunResult> runSweep(const SweepGrid& grid, const SweepRunOptions& options = {});

}  // namespace posturelab
