// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab-cli run … --plots png,pdf,svg`: the torque and error figures of the runs, drawn
/// by the workbench's own plot widgets on Qt's offscreen platform and written beside the traces.
///
/// Files: DIR/torques-<controller>.<format> for each run (the torque dock's figure) and
/// DIR/errors.<format> (the error dock's figure; with more than one controller, "compare" on,
/// the scene's own controller first).

#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/result.hpp"
#include "engine/sim/simulation.hpp"
#include "widgets/run_figures.hpp"

namespace posturelab::cli {

/// The plot options of one `run` invocation.
struct RunPlotRequest {
  std::vector<widgets::PlotFormat> formats;  ///< empty: no plots asked for
  widgets::FigureOptions figure;             ///< size, resolution, joint, log scale
};

/// The options `run` accepts for plots, with their value counts (Arguments::parse).
void addRunPlotOptions(std::map<std::string, int>& valueCounts);

/// Reads --plots LIST, --plot-size WxH [logical px], --plot-dpi D, --plot-joint J|all,
/// --plot-log; `links` bounds --plot-joint. Fails naming the option and the bad value; the
/// other plot options without --plots also fail (they would do nothing).
Result<RunPlotRequest> readRunPlotRequest(const Arguments& args, int links);

/// Renders every figure in every format and stages it into `files` under `directory`.
/// Creates the offscreen QApplication on first use (QT_QPA_PLATFORM is set to "offscreen"
/// unless the caller chose a platform). `own` is the scene's controller (first in "compare").
Result<std::monostate> stageRunPlots(const RunPlotRequest& request,
                                     const std::vector<SimulationRun>& runs, ControllerType own,
                                     const std::string& sceneName, const std::string& directory,
                                     StagedFiles& files);

}  // namespace posturelab::cli
