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
/// - the plots (torque per joint — at most kReplayPlottedJoints joints, evenly spaced from the
///   first to the last, on a longer arm —, tip error): every row when there are at most
///   2·kReplayPlotBuckets of them, otherwise kReplayPlotBuckets time buckets of equal numbers
///   of rows, each as the (minimum, maximum) of its rows, so that no peak is lost; values to
///   6 significant digits;
/// - the summary (summary.json's numbers) and the desired arm (q_des) for the ghost.
/// The page shows the scene's file text (escaped), and `#t=T` opens at the frame nearest T.
///
/// Its size grows as (runs + 1) · frames · n (the arm's angles): a page above
/// kReplayPageBudgetBytes is refused up front (checkReplayPageSize), before anything runs, since
/// a browser takes minutes or gives up on it (Debian's headless chromium: the 1000-link arm's
/// 19 MB page in 40–64 s, a 10000-link arm's 187 MB page not in 300 s).

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {

/// Time buckets of a decimated plot series.
inline constexpr int kReplayPlotBuckets = 500;
/// The lowest frame rate of the arm in a replay [frames per second of run time].
inline constexpr double kReplayFrameRate = 60.0;

/// The most joints the torque plot draws; the trace keeps them all.
inline constexpr int kReplayPlottedJoints = 24;
/// The largest page a replay writes [bytes] (32 MiB).
inline constexpr std::uint64_t kReplayPageBudgetBytes = std::uint64_t{32} << 20;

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

/// The joints (0-based, increasing) whose torques a replay plots for an arm of `links` links:
/// all of them up to kReplayPlottedJoints, otherwise that many, round(k·(n − 1)/(K − 1)) for
/// k = 0 … K − 1 (the first and the last joint among them).
std::vector<int> replayPlottedJoints(int links);

/// An upper estimate of the page's size [bytes] for `runs` runs of `scene` (each of N + 1 trace
/// rows at the scene's dt) and a scene text of `sceneTextBytes` bytes: per frame and link ≤ 9
/// characters of angle for each run and the desired ghost, ≤ 120 for a frame's t, tip and λ, ≤ 13
/// per plotted value, the text escaped (≤ 6 characters per byte), and the page's own ≈ 30 kB.
/// Saturates at 2^64 − 1; the scene need not be valid.
std::uint64_t replayPageBytesEstimate(const Scene& scene, int runs, std::size_t sceneTextBytes);

/// Ok when replayPageBytesEstimate ≤ kReplayPageBudgetBytes; otherwise one line with the
/// estimate, the budget and what makes the page smaller, e.g. "the replay of 10000 links × 481
/// frames × 1 run would be ≈ 87 MB, more than a browser opens well (the limit is 32 MiB): replay
/// fewer controllers, a shorter /timing/duration or fewer links".
Result<std::monostate> checkReplayPageSize(const Scene& scene, int runs, std::size_t sceneTextBytes);

/// The whole page. Fails when there is no run, a run has no rows kept (a streamed trace) or the
/// page would be larger than kReplayPageBudgetBytes (checkReplayPageSize).
Result<std::string> replayReportHtml(const ReplayReportInput& input);

}  // namespace posturelab
