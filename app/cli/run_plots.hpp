// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab-cli run … --plots png,pdf,svg`: the torque and error figures of the runs, drawn
/// by the workbench's own plot widgets on Qt's offscreen platform and written beside the traces.
///
/// Files: DIR/torques-<controller>.<format> for each run (the torque dock's figure) and
/// DIR/errors.<format> (the error dock's figure; with more than one controller, "compare" on,
/// the scene's own controller first); for a time-optimal scene also DIR/phase-plane.<format>
/// (the Phase plane dock's figure: ż(z) under the maximum-velocity curve).

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "posturelab/core/atomic_file.hpp"
#include "posturelab/control/time_optimal_scaling.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab::cli {

/// The plot options of one `run` invocation (formats, size, resolution, joint, log scale).
/// Defined where the figures are drawn (run_plots.cpp); a build without the GUI libraries
/// (POSTURELAB_BUILD_GUI=OFF, run_plots_without_gui.cpp) has none.
struct RunPlotRequest;

/// The plot options of `run` as given on the command line (empty: not given).
struct RunPlotArguments {
  std::string formats;  ///< --plots png,pdf,svg
  std::string size;     ///< --plot-size WxH [logical px]
  std::string dpi;      ///< --plot-dpi D
  std::string joint;    ///< --plot-joint J|all (1-based)
  bool log = false;     ///< --plot-log
};

/// The process's QApplication: the plot widgets need one. Created once, on the offscreen
/// platform unless QT_QPA_PLATFORM says otherwise, and kept until exit.
void ensureApplication();

/// The figures' size without --plot-size [logical px at 96 per inch] and resolution without
/// --plot-dpi [dots per inch]: declared here, where --help prints them, so that posturelab-cli
/// prints them without the plot widgets (app/cli/helper_hand_over.hpp); the figures use them.
inline constexpr int kDefaultPlotWidth = 1000;
inline constexpr int kDefaultPlotHeight = 600;
inline constexpr double kDefaultPlotDotsPerInch = 96.0;

/// What a build without the GUI libraries says of every plot option (…_without_gui.cpp).
inline constexpr const char* kPlotsNeedGui = "needs a build with the GUI libraries (this one was built "
                                             "with POSTURELAB_BUILD_GUI=OFF)";

/// Adds --plots, --plot-size, --plot-dpi, --plot-joint and --plot-log to `command`
/// (run_plot_options.cpp; run_plot_options_without_gui.cpp in a build without the GUI libraries).
void addRunPlotOptions(CLI::App& command, RunPlotArguments& arguments);

/// Reads the plot options; `links` bounds --plot-joint. Null when no plots were asked for.
/// Fails naming the option and the bad value; the other plot options without --plots also fail
/// (they would do nothing); without the GUI libraries every plot option fails, saying so.
Result<std::shared_ptr<const RunPlotRequest>> readRunPlotRequest(const RunPlotArguments& arguments,
                                                                 int links);

/// The file name suffixes of the request's formats ("png", "pdf", "svg"), in its order.
std::vector<std::string> plotFileSuffixes(const RunPlotRequest& request);

/// Renders every figure in every format and stages it into `files` under `directory`.
/// Creates the offscreen QApplication on first use (QT_QPA_PLATFORM is set to "offscreen"
/// unless the caller chose a platform). `scene`: its name titles the figures, its controller
/// comes first in "compare", its motors' limits are drawn in the torque figures. `retimed`: the
/// time-optimal scene's retiming with its phase plane (null: no phase-plane figure).
Result<std::monostate> stageRunPlots(const RunPlotRequest& request,
                                     const std::vector<SimulationRun>& runs, const Scene& scene,
                                     const std::string& directory, StagedFiles& files,
                                     const TimeOptimalTiming* retimed = nullptr);

}  // namespace posturelab::cli
