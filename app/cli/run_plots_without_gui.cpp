// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// `run --plots` in a build without the GUI libraries (POSTURELAB_BUILD_GUI=OFF): the figures
/// are drawn by the workbench's Qt plot widgets, which this build does not have, so every plot
/// option is accepted by the parser and refused before anything runs or is written.

#include "app/cli/run_plots.hpp"

namespace posturelab::cli {

namespace {
constexpr const char* kNeedsGui = "needs a build with the GUI libraries (this one was built "
                                  "with POSTURELAB_BUILD_GUI=OFF)";
}  // namespace

void addRunPlotOptions(CLI::App& command, RunPlotArguments& arguments) {
  const std::string unavailable = std::string(" (") + kNeedsGui + ")";
  command.add_option("--plots", arguments.formats, "the workbench's figures" + unavailable)
      ->option_text("FMT[,FMT…]");
  command.add_option("--plot-size", arguments.size, "figure size" + unavailable)->option_text("WxH");
  command.add_option("--plot-dpi", arguments.dpi, "figure resolution" + unavailable)->option_text("D");
  command.add_option("--plot-joint", arguments.joint, "torque figures' joint" + unavailable)
      ->option_text("J|all");
  command.add_flag("--plot-log", arguments.log, "logarithmic error axes" + unavailable);
}

Result<std::shared_ptr<const RunPlotRequest>> readRunPlotRequest(const RunPlotArguments& args, int) {
  const std::pair<const char*, bool> given[] = {{"--plots", !args.formats.empty()},
                                                {"--plot-size", !args.size.empty()},
                                                {"--plot-dpi", !args.dpi.empty()},
                                                {"--plot-joint", !args.joint.empty()},
                                                {"--plot-log", args.log}};
  for (const auto& [option, set] : given)
    if (set) return fail(std::string(option) + " " + kNeedsGui);
  return std::shared_ptr<const RunPlotRequest>();
}

std::vector<std::string> plotFileSuffixes(const RunPlotRequest&) { return {}; }

Result<std::monostate> stageRunPlots(const RunPlotRequest&, const std::vector<SimulationRun>&,
                                     ControllerType, const std::string&, const std::string&,
                                     StagedFiles&) {
  return fail(std::string("plots ") + kNeedsGui);
}

}  // namespace posturelab::cli
