// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// The plot options of `run` as --help shows them, without Qt: posturelab-cli defines them
/// (and hands a command line that uses them to its helper), the helper reads them
/// (run_plots.cpp).

#include "app/cli/run_plots.hpp"

namespace posturelab::cli {

void addRunPlotOptions(CLI::App& command, RunPlotArguments& arguments) {
  command.add_option("--plots", arguments.formats,
                     "also write the workbench's figures DIR/torques-<controller>.FMT and "
                     "DIR/errors.FMT in each format: png, pdf, svg (needs --out)")
      ->option_text("FMT[,FMT…]");
  command.add_option("--plot-size", arguments.size,
                     "figure size in logical pixels at 96 per inch")
      ->option_text("WxH")
      ->default_str(std::to_string(kDefaultPlotWidth) + "x" + std::to_string(kDefaultPlotHeight));
  command.add_option("--plot-dpi", arguments.dpi,
                     "resolution: scales PNG pixels, sets the page size of PDF and SVG")
      ->option_text("D")
      ->default_str(CLI::detail::to_string(kDefaultPlotDotsPerInch));
  command.add_option("--plot-joint", arguments.joint, "torque figures: one joint (1 … n) or all")
      ->option_text("J|all")
      ->default_str("all");
  command.add_flag("--plot-log", arguments.log, "error figure: logarithmic value axes");
}

}  // namespace posturelab::cli
