// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// `stability --plots`: the heat maps drawn by widgets/stability_map_plot and rendered by
/// widgets/plot_export, as the Stability dock shows them.

#include "app/cli/stability_plots.hpp"

#include <filesystem>
#include <optional>

#include <qcustomplot.h>

#include "app/cli/run_plots.hpp"
#include "widgets/plot_export.hpp"
#include "widgets/stability_map_plot.hpp"

namespace posturelab::cli {

Result<std::vector<std::string>> readStabilityPlotFormats(const std::string& list) {
  std::vector<std::string> suffixes;
  if (list.empty()) return suffixes;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    const auto format = widgets::plotFormatFromName(name);
    if (!format) return fail("--plots: unknown format '" + name + "' (png, pdf, svg)");
    suffixes.push_back(widgets::toSuffix(*format).toStdString());
    start = comma + 1;
  }
  return suffixes;
}

Result<std::monostate> stageStabilityPlots(const std::vector<StabilityMap>& maps, const Scene& scene,
                                           const std::vector<std::string>& suffixes, bool logarithmic,
                                           const std::string& directory, StagedFiles& files) {
  ensureApplication();
  // The scene's gains are marked when they are uniform (the map's gains are).
  auto gains = scene.controllerSettings();
  std::optional<QPointF> own;
  if (gains && gains->kp.size() > 0 && (gains->kp.array() == gains->kp[0]).all() &&
      (gains->kv.array() == gains->kv[0]).all())
    own = QPointF(gains->kp[0], gains->kv[0]);
  for (const StabilityMap& map : maps) {
    QCustomPlot plot;
    widgets::StabilityMapMarks marks;
    marks.sceneGains = own;
    marks.suggestion = map.suggestion;
    marks.logarithmic = logarithmic;
    marks.title = QStringLiteral("%1 · %2, dt = %3 s")
                      .arg(QString::fromUtf8(toString(map.integrator).data()),
                           QString::fromUtf8(toString(scene.controller.type).data()))
                      .arg(scene.simulation.dt);
    widgets::showStabilityMap(plot, map, marks);
    widgets::PlotExportOptions options;
    options.width = 900;
    options.height = 700;
    options.title = marks.title;
    for (const std::string& suffix : suffixes) {
      const auto format = widgets::plotFormatFromName(suffix);
      if (!format) return fail("--plots: unknown format '" + suffix + "' (png, pdf, svg)");
      auto bytes = widgets::renderPlot(plot, *format, options);
      if (!bytes) return bytes.failure();
      const std::string file =
          (std::filesystem::path(directory) / ("stability-" + std::string(toString(map.integrator)) + "." + suffix))
              .string();
      if (auto staged = files.stage(file, std::string(bytes->constData(), static_cast<std::size_t>(bytes->size())));
          !staged)
        return staged.failure();
    }
  }
  return std::monostate();
}

}  // namespace posturelab::cli
