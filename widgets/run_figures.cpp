// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/run_figures.hpp"

#include "widgets/error_plot.hpp"
#include "widgets/phase_plane_plot.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/trace_series.hpp"

namespace posturelab::widgets {

void showRunTorques(TorquePlot& plot, const SimulationRun& run) {
  // A copy shares the trace's rows (engine/sim/trace.hpp): the plot keeps the run it shows.
  plot.setFigure(buildTorqueFigure(std::make_shared<const SimulationRun>(run)));
}

void showRunErrors(ErrorPlot& plot, const std::vector<const SimulationRun*>& runs) {
  QVector<ErrorSeries> series;
  for (const SimulationRun* run : runs) series.push_back(errorSeries(*run));
  plot.setRuns(series);
}

Result<PreparedPlot> prepareTorqueFigure(const SimulationRun& run, PlotFormat format,
                                         const FigureOptions& options) {
  TorquePlot plot;
  showRunTorques(plot, run);
  plot.setTorqueLimits(options.limits.limit, options.limits.feedforwardLimit);
  plot.setSaturatedIntervals(saturatedIntervals(run.trace));
  plot.setSelectedJoint(options.joint);
  plot.resetView();
  return preparePlot(*plot.plot(), format, options.page);
}

Result<PreparedPlot> prepareErrorFigure(const std::vector<const SimulationRun*>& runs,
                                        PlotFormat format, const FigureOptions& options) {
  if (runs.empty()) return fail("no run to plot");
  ErrorPlot plot;
  plot.setCompare(runs.size() > 1);
  plot.setLogScale(options.logScale);
  showRunErrors(plot, runs);
  plot.resetView();
  return preparePlot(*plot.plot(), format, options.page);
}

Result<PreparedPlot> preparePhasePlaneFigure(const TimeOptimalTiming& retimed, PlotFormat format,
                                             const FigureOptions& options) {
  if (retimed.phasePlane.z.size() < 2) return fail("no phase plane to plot");
  PhasePlanePlot plot;
  plot.setPhasePlane(retimed.phasePlane, retimed.duration);
  return preparePlot(*plot.plot(), format, options.page);
}

Result<QByteArray> renderTorqueFigure(const SimulationRun& run, PlotFormat format,
                                      const FigureOptions& options) {
  auto prepared = prepareTorqueFigure(run, format, options);
  if (!prepared) return prepared.failure();
  return finishPlot(*prepared);
}

Result<QByteArray> renderErrorFigure(const std::vector<const SimulationRun*>& runs,
                                     PlotFormat format, const FigureOptions& options) {
  auto prepared = prepareErrorFigure(runs, format, options);
  if (!prepared) return prepared.failure();
  return finishPlot(*prepared);
}

Result<QByteArray> renderPhasePlaneFigure(const TimeOptimalTiming& retimed, PlotFormat format,
                                          const FigureOptions& options) {
  auto prepared = preparePhasePlaneFigure(retimed, format, options);
  if (!prepared) return prepared.failure();
  return finishPlot(*prepared);
}

std::vector<const SimulationRun*> inCompareOrder(const std::vector<SimulationRun>& runs,
                                                 ControllerType own) {
  std::vector<ControllerType> order{own};
  for (ControllerType other : comparedControllers(own)) order.push_back(other);
  std::vector<const SimulationRun*> sorted;
  for (ControllerType type : order)
    for (const SimulationRun& run : runs)
      if (run.controller == type) sorted.push_back(&run);
  return sorted;
}

}  // namespace posturelab::widgets
