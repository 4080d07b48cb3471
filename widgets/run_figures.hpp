// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What the torque and error plots show of simulation runs, in one place, so the workbench's
/// docks, its File ▸ Export ▸ Plots and `posturelab-cli run --plots` draw the same figures.

#include <QByteArray>

#include <vector>

#include "posturelab/control/time_optimal_scaling.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/sim/simulation.hpp"
#include "widgets/motor_marks.hpp"
#include "widgets/plot_export.hpp"

namespace posturelab::widgets {

class ErrorPlot;
class TorquePlot;

/// The torques of `run` in `plot`: τ_ff dashed for the controllers that apply it
/// (feedforward, open loop), τ solid for every controller; a heat map for many joints
/// (widgets/torque_figure.hpp). Builds the figure on the calling thread: the workbench's
/// results come with theirs (SimulationResult::torqueFigure).
void showRunTorques(TorquePlot& plot, const SimulationRun& run);

/// The errors of `runs` in `plot`: runs[0] the scene's own controller, the others shown with
/// compare on (the caller sets compare).
void showRunErrors(ErrorPlot& plot, const std::vector<const SimulationRun*>& runs);

/// What to show in an exported figure, beyond its size.
struct FigureOptions {
  PlotExportOptions page;  ///< size, resolution and title of the file
  int joint = -1;          ///< torque figure: joint (0-based) or −1 for all joints
  bool logScale = false;   ///< error figure: logarithmic value axes
  TorqueLimitLines limits; ///< torque figure: the motors' ±limit and ±f·limit lines (0: none)
};

/// The torque figure of `run`, whole run, as the torque dock draws it: fresh plot, fitted axes,
/// no playback cursor, the limit lines of `options` and the run's saturated stretches shaded.
/// GUI thread only.
Result<QByteArray> renderTorqueFigure(const SimulationRun& run, PlotFormat format,
                                      const FigureOptions& options);

/// The error figure of `runs` (runs[0] the scene's own controller; more than one: compare on),
/// whole run, as the error dock draws it. GUI thread only.
Result<QByteArray> renderErrorFigure(const std::vector<const SimulationRun*>& runs,
                                     PlotFormat format, const FigureOptions& options);

/// The phase-plane figure of a retiming with its phase plane, as the Phase plane dock draws it
/// (widgets/phase_plane_plot.hpp). GUI thread only.
Result<QByteArray> renderPhasePlaneFigure(const TimeOptimalTiming& retimed, PlotFormat format,
                                          const FigureOptions& options);

/// The GUI-thread halves of the three figures above (widgets/plot_export.hpp: finishPlot does
/// the rest on any thread). GUI thread only.
Result<PreparedPlot> prepareTorqueFigure(const SimulationRun& run, PlotFormat format, const FigureOptions& options);
Result<PreparedPlot> prepareErrorFigure(const std::vector<const SimulationRun*>& runs, PlotFormat format,
                                        const FigureOptions& options);
Result<PreparedPlot> preparePhasePlaneFigure(const TimeOptimalTiming& retimed, PlotFormat format,
                                             const FigureOptions& options);

/// `runs` in the workbench's compare order: the run of `own` first (if present), then the
/// others as comparedControllers(own) lists them.
std::vector<const SimulationRun*> inCompareOrder(const std::vector<SimulationRun>& runs,
                                                 ControllerType own);

}  // namespace posturelab::widgets
