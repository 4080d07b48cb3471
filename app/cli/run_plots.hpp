// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab-cli run … --plots png,pdf,svg`: the torque and error figures of the runs, drawn
/// by the workbench's own plot widgets on Qt's offscreen platform and written beside the traces.
///
/// Files: DIR/torques-<controller>.<format> for each run (the torque dock's figure) and
/// DIR/errors.<format> (the error dock's figure; with more than one controller, "compare" on,
/// the scene's own controller first).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/result.hpp"
#include "engine/sim/simulation.hpp"

namespace posturelab::cli {

/// The plot options of one `run` invocation (formats, size, resolution, joint, log scale).
/// Defined where the figures are drawn (run_plots.cpp); a build without the GUI libraries
/// (POSTURELAB_BUILD_GUI=OFF, run_plots_without_gui.cpp) has none.
struct RunPlotRequest;

/// The options `run` accepts for plots, with their value counts (Arguments::parse).
inline void addRunPlotOptions(std::map<std::string, int>& valueCounts) {
  valueCounts.emplace("--plots", 1);
  valueCounts.emplace("--plot-size", 1);
  valueCounts.emplace("--plot-dpi", 1);
  valueCounts.emplace("--plot-joint", 1);
  valueCounts.emplace("--plot-log", 0);
}

/// Reads --plots LIST, --plot-size WxH [logical px], --plot-dpi D, --plot-joint J|all,
/// --plot-log; `links` bounds --plot-joint. Null when no plots were asked for. Fails naming the
/// option and the bad value; the other plot options without --plots also fail (they would do
/// nothing); without the GUI libraries every plot option fails, saying so.
Result<std::shared_ptr<const RunPlotRequest>> readRunPlotRequest(const Arguments& args, int links);

/// Renders every figure in every format and stages it into `files` under `directory`.
/// Creates the offscreen QApplication on first use (QT_QPA_PLATFORM is set to "offscreen"
/// unless the caller chose a platform). `own` is the scene's controller (first in "compare").
Result<std::monostate> stageRunPlots(const RunPlotRequest& request,
                                     const std::vector<SimulationRun>& runs, ControllerType own,
                                     const std::string& sceneName, const std::string& directory,
                                     StagedFiles& files);

}  // namespace posturelab::cli
