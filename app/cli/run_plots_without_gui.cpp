// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// `run --plots` in a build without the GUI libraries (POSTURELAB_BUILD_GUI=OFF): the figures
/// are drawn by the workbench's Qt plot widgets, which this build does not have, so every plot
/// option is refused before anything runs or is written. posturelab-cli of a GUI build links
/// these too: it hands every command line with plot options to its helper before they are read
/// (app/cli/helper_hand_over.hpp), so it reaches them only without any.

#include "app/cli/run_plots.hpp"

namespace posturelab::cli {

Result<std::shared_ptr<const RunPlotRequest>> readRunPlotRequest(const RunPlotArguments& args, int) {
  const std::pair<const char*, bool> given[] = {{"--plots", !args.formats.empty()},
                                                {"--plot-size", !args.size.empty()},
                                                {"--plot-dpi", !args.dpi.empty()},
                                                {"--plot-joint", !args.joint.empty()},
                                                {"--plot-log", args.log}};
  for (const auto& [option, set] : given)
    if (set) return fail(std::string(option) + " " + kPlotsNeedGui);
  return std::shared_ptr<const RunPlotRequest>();
}

std::vector<std::string> plotFileSuffixes(const RunPlotRequest&) { return {}; }

Result<std::monostate> stageRunPlots(const RunPlotRequest&, const std::vector<SimulationRun>&, const Scene&,
                                     const std::string&, StagedFiles&, const TimeOptimalTiming*) {
  return fail(std::string("plots ") + kPlotsNeedGui);
}

}  // namespace posturelab::cli
