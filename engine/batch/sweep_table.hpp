// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The table of a sweep, one row per run, and its files:
///   DIR/sweep.csv (or DIR/sweep-K-of-N.csv for shard K of N), columns
///     run, <one per --vary pointer, named by the pointer>, controller, plant, status, steps,
///     max_posture_error, rms_posture_error, max_tip_error, rms_tip_error, max_abs_torque,
///     spectral_radius, sim_seconds
///   rows in increasing run; numbers written round-trip exact (shortest form), an empty
///   spectral_radius when it was not estimated; RFC 4180 quoting where a field needs it;
///   DIR/sweep.json (or DIR/sweep-K-of-N.json) beside it: what sweep the rows belong to —
///     {"format": "posturelab-sweep", "version": 1, "scene", "fingerprint", "runs" (of the
///      whole grid), "shard", "shards", "columns", "axes": [{"pointer", "values"}],
///      "controllers", "plant"}
///   so that `sweep-merge` can refuse a shard of another sweep by name.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "posturelab/core/result.hpp"
#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/sim/trace.hpp"

namespace posturelab {

/// One run of a sweep.
struct SweepRow {
  long long run = 0;                ///< index in the grid's run order
  std::vector<std::string> values;  ///< labels of the grid point's values, one per axis
  ControllerType controller = ControllerType::Feedforward;
  std::string plant;                ///< "rigid", "box2d"
  RunStatus status = RunStatus::Ok;
  int steps = 0;
  TraceSummary summary;
  std::optional<double> spectralRadius;
  double simSeconds = 0.0;          ///< wall time of the simulation alone [s]
};

/// The column names of a grid's table.
std::vector<std::string> sweepColumns(const SweepGrid& grid);
/// File names of a shard (or of the whole sweep when shard is 1 of 1): "sweep.csv" /
/// "sweep-3-of-8.csv" and the matching ".json".
std::string sweepTableName(const SweepShard& shard);
std::string sweepInfoName(const SweepShard& shard);

/// The CSV text of rows (in the order given) under the grid's header.
std::string sweepTableCsv(const SweepGrid& grid, const std::vector<SweepRow>& rows);
/// The sidecar JSON text of a shard of the grid.
std::string sweepInfoJson(const SweepGrid& grid, const SweepShard& shard);

/// What sweep-merge did.
struct SweepMergeResult {
  int shards = 0;                ///< N
  long long rows = 0;            ///< runs merged
  std::string tablePath, infoPath;  ///< DIR/sweep.csv, DIR/sweep.json
};

/// Joins DIR/sweep-K-of-N.csv for K = 1 … N into DIR/sweep.csv (rows ordered by run) and
/// DIR/sweep.json, written atomically. Refuses, naming the file: no shards, shards of different
/// N, a missing shard, a shard without its .json, a shard of a different sweep (fingerprint,
/// header or size), a shard whose rows are not exactly its runs, a run given twice.
Result<SweepMergeResult> mergeSweepShards(const std::string& directory);

/// Splits one CSV line into fields (RFC 4180 quotes); fails on an unterminated quote.
Result<std::vector<std::string>> splitCsvLine(const std::string& line);

}  // namespace posturelab
