// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The interactive replay of `posturelab-cli report` and File ▸ Export ▸ Interactive replay:
/// one HTML file that needs nothing else (page, script, style and data inline,
/// resources/report/), with a Content-Security-Policy that lets only its own script and style
/// run (their SHA-256 hashes) and loads nothing (default-src 'none').
///
/// What it carries of each run (the data block `<script type="application/json"
/// id="replay-data">`, a posturelab-replay document):
/// - the arm's frames: every s-th trace row and the last, s = max(1, ⌊1 / (60 Hz · dt)⌋), so
///   never fewer than 60 frames per second of the run (the paper's 5 ms: s = 3, 66.7 frames/s);
///   per frame t, tip (x, y) and λ = (a1, a2, α0) exactly as in the trace (shortest round-trip
///   decimals), and q to 1e-5 rad (drawing only);
/// - the plots (torque per joint, tip error): every row when there are at most
///   2·kReplayPlotBuckets of them, otherwise kReplayPlotBuckets time buckets of equal numbers
///   of rows, each as the (minimum, maximum) of its rows, so that no peak is lost; values to
///   6 significant digits;
/// - the summary (summary.json's numbers) and the desired arm (q_des) for the ghost.
/// The page shows the scene's file text (escaped), and `#t=T` opens at the frame nearest T.

#include <string>
#include <vector>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {

/// Time buckets of a decimated plot series.
inline constexpr int kReplayPlotBuckets = 500;
/// The lowest frame rate of the arm in a replay [frames per second of run time].
inline constexpr double kReplayFrameRate = 60.0;

/// What a replay shows.
struct ReplayReportInput {
  const Scene* scene = nullptr;   ///< the scene that was run (geometry, obstacles, name)
  std::string sceneText;          ///< the scene as its file reads (shown escaped), may be empty
  std::vector<const SimulationRun*> runs;  ///< ≥ 1, each with its whole trace in memory
  std::string version;            ///< PostureLab's version, shown on the page
};

/// The trace rows a replay keeps as frames of a run of `rows` rows at step dt [s]: 0, s, 2s, …
/// and the last row.
std::vector<int> replayFrameRows(int rows, double dt);

/// The whole page. Fails when there is no run or a run has no rows kept (a streamed trace).
Result<std::string> replayReportHtml(const ReplayReportInput& input);

}  // namespace posturelab
