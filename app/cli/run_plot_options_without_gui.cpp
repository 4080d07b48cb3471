// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// The plot options of `run` in a build without the GUI libraries (POSTURELAB_BUILD_GUI=OFF):
/// accepted by the parser, each one's help saying that this build cannot draw
/// (run_plots_without_gui.cpp refuses them).

#include "app/cli/run_plots.hpp"

namespace posturelab::cli {

void addRunPlotOptions(CLI::App& command, RunPlotArguments& arguments) {
  const std::string unavailable = std::string(" (") + kPlotsNeedGui + ")";
  command.add_option("--plots", arguments.formats, "the workbench's figures" + unavailable)
      ->option_text("FMT[,FMT…]");
  command.add_option("--plot-size", arguments.size, "figure size" + unavailable)->option_text("WxH");
  command.add_option("--plot-dpi", arguments.dpi, "figure resolution" + unavailable)->option_text("D");
  command.add_option("--plot-joint", arguments.joint, "torque figures' joint" + unavailable)
      ->option_text("J|all");
  command.add_flag("--plot-log", arguments.log, "logarithmic error axes" + unavailable);
}

}  // namespace posturelab::cli
