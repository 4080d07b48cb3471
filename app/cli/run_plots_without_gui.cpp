// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// `run --plots` in a build without the GUI libraries (POSTURELAB_BUILD_GUI=OFF): the figures
/// are drawn by the workbench's Qt plot widgets, which this build does not have, so every plot
/// option is refused before anything runs or is written.

#include "app/cli/run_plots.hpp"

namespace posturelab::cli {

Result<std::shared_ptr<const RunPlotRequest>> readRunPlotRequest(const Arguments& args, int) {
  for (const char* option : {"--plots", "--plot-size", "--plot-dpi", "--plot-joint", "--plot-log"})
    if (args.has(option))
      return fail(std::string(option) +
                  " needs a build with the GUI libraries (this one was built with "
                  "POSTURELAB_BUILD_GUI=OFF)");
  return std::shared_ptr<const RunPlotRequest>();
}

Result<std::monostate> stageRunPlots(const RunPlotRequest&, const std::vector<SimulationRun>&,
                                     ControllerType, const std::string&, const std::string&,
                                     StagedFiles&) {
  return fail("plots need a build with the GUI libraries (POSTURELAB_BUILD_GUI=OFF)");
}

}  // namespace posturelab::cli
