// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What the torque plot shows of one run, built off the GUI thread so that handing it to the
/// plot costs the GUI thread an amount bounded independently of the number of links: up to
/// kMaxCurveJoints joints, every joint's τ_ff and τ as curves; above that, a heat map of τ
/// (joint × time) of at most kHeatRows × kHeatColumns cells, and the curves of one joint at a
/// time, read from the run when that joint is picked.

#include <memory>
#include <vector>

#include "posturelab/sim/simulation.hpp"
#include "widgets/plot_series.hpp"

namespace posturelab::widgets {

/// Arms with more joints than this show the heat map for "all joints".
inline constexpr int kMaxCurveJoints = 12;
/// The heat map's rows (joint bins) and columns (time bins) at most: finer than the plots'
/// pixels on any screen the workbench is laid out for.
inline constexpr int kHeatRows = 256;
inline constexpr int kHeatColumns = 1024;

/// τ of all joints binned: cell (r, c) holds, of the samples of joints in bin r at times in
/// bin c, the one of largest magnitude (with its sign), so no peak is lost.
struct TorqueHeatMap {
  int rows = 0;       ///< joint bins; bin r holds joints ⌊r·n/rows⌋ … ⌊(r+1)·n/rows⌋ − 1 (0-based)
  int columns = 0;    ///< time bins; bin c holds rows ⌊c·K/columns⌋ … of the trace
  double t0 = 0.0;    ///< centre time of the first time bin [s]
  double t1 = 0.0;    ///< centre time of the last time bin [s]
  double peak = 0.0;  ///< largest |τ| of all cells [N·m]
  std::vector<double> cells;  ///< cells[r·columns + c] [N·m]
};

/// One joint's curves: τ_ff (no joints when the controller does not apply it) and τ.
struct JointTorques {
  JointSeries feedforward;
  JointSeries applied;
};

/// The torque plot's data of one run.
struct TorqueFigure {
  int joints = 0;  ///< n
  /// Every joint's curves (joints ≤ kMaxCurveJoints); no joints otherwise.
  JointTorques all;
  /// joints > kMaxCurveJoints: τ binned; empty otherwise.
  TorqueHeatMap heat;
  /// The run the figure was built from (kept alive for jointTorques).
  std::shared_ptr<const SimulationRun> run;
};

/// Whether `run`'s controller applies τ_ff (feedforward, open loop): only then is it drawn.
bool appliesFeedforward(const SimulationRun& run);

/// The figure of `run`. Any thread; O(n·K) for n joints and K trace rows.
std::shared_ptr<const TorqueFigure> buildTorqueFigure(std::shared_ptr<const SimulationRun> run);

/// The curves of joint `joint` (0-based) of the figure's run: O(K), whatever n.
JointTorques jointTorques(const TorqueFigure& figure, int joint);

}  // namespace posturelab::widgets
