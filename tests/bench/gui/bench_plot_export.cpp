// SPDX-License-Identifier: GPL-3.0-or-later
// What a plot costs the GUI thread: the torque figure of the paper scene's feedforward run (10
// joints, 20 curves of 1601 samples) exported as PNG, and the live torque plot replotted.
// Counters are the calling thread's CPU time, so other processes on the shared machine do not
// count:
//   BM_PlotExportPng/dpi   gui_ms     preparePlot: laying the figure out and recording it (the
//                                     GUI thread's part of File ▸ Export ▸ Plots);
//                          worker_ms  finishPlot: rasterising at dpi/96 and encoding (a worker's).
//   BM_TorquePlotReplot/w  replot_ms  one replot of the dock's 900×300 torque plot, all joints,
//                                     w = 0: the shipped 1-device-pixel pens (widgets/curve_pen),
//                                     w = 12: the 1.2-px pens the plot had before, for comparison.
#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include <qcustomplot.h>

#include "bench/gui/bench_gui_support.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/run/run_scene.hpp"
#include "widgets/plot_export.hpp"
#include "widgets/run_figures.hpp"
#include "widgets/torque_plot.hpp"

namespace {

using namespace posturelab;

using bench::ensureWidgetApplication;
using bench::threadCpuSeconds;

/// The paper scene's feedforward run, simulated once.
const SimulationRun* paperRun(benchmark::State& state) {
  static std::optional<SceneRuns> ran;
  if (!ran) {
    auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
    if (!scene) {
      state.SkipWithError(scene.error().c_str());
      return nullptr;
    }
    auto result = runScene(*scene, std::vector<ControllerType>{ControllerType::Feedforward});
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return nullptr;
    }
    ran = std::move(*result);
  }
  return &ran->runs.front();
}

void BM_PlotExportPng(benchmark::State& state) {
  if (!ensureWidgetApplication()) return state.SkipWithError("a QGuiApplication without widgets is running");
  const SimulationRun* run = paperRun(state);
  if (run == nullptr) return;
  widgets::FigureOptions figure;
  figure.page.dotsPerInch = static_cast<double>(state.range(0));
  double gui = 0.0, worker = 0.0;
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    auto prepared = widgets::prepareTorqueFigure(*run, widgets::PlotFormat::Png, figure);
    const double drawn = threadCpuSeconds();
    if (!prepared) return state.SkipWithError(prepared.error().c_str());
    auto bytes = widgets::finishPlot(*prepared);
    worker += threadCpuSeconds() - drawn;
    gui += drawn - start;
    if (!bytes) return state.SkipWithError(bytes.error().c_str());
    benchmark::DoNotOptimize(bytes->size());
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["gui_ms"] = 1e3 * gui / iterations;
  state.counters["worker_ms"] = 1e3 * worker / iterations;
}
BENCHMARK(BM_PlotExportPng)->Arg(96)->Arg(300)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_TorquePlotReplot(benchmark::State& state) {
  if (!ensureWidgetApplication()) return state.SkipWithError("a QGuiApplication without widgets is running");
  const SimulationRun* run = paperRun(state);
  if (run == nullptr) return;
  widgets::TorquePlot plot;
  plot.resize(900, 300);
  plot.show();
  widgets::showRunTorques(plot, *run);
  QCoreApplication::processEvents();
  if (state.range(0) > 0)
    for (int k = 0; k < plot.plot()->graphCount(); ++k) {
      QPen pen = plot.plot()->graph(k)->pen();
      pen.setCosmetic(false);
      pen.setWidthF(state.range(0) / 10.0);
      plot.plot()->graph(k)->setPen(pen);
    }
  double cpu = 0.0;
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    plot.plot()->replot(QCustomPlot::rpImmediateRefresh);
    cpu += threadCpuSeconds() - start;
  }
  state.counters["replot_ms"] = 1e3 * cpu / static_cast<double>(state.iterations());
  state.counters["curves"] = plot.plot()->graphCount();
}
BENCHMARK(BM_TorquePlotReplot)->Arg(0)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
