// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/run_plots.hpp"

#include "app/cli/cli_options.hpp"

#include <QApplication>
#include <QByteArray>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "widgets/run_figures.hpp"

namespace posturelab::cli {

struct RunPlotRequest {
  std::vector<widgets::PlotFormat> formats;  ///< at least one
  widgets::FigureOptions figure;             ///< size, resolution, joint, log scale
};

void ensureApplication() {
  if (QCoreApplication::instance()) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "posturelab-cli";
  static char* argv[] = {name, nullptr};
  // Qt's notes (a missing XDG_RUNTIME_DIR, the offscreen plugin's limits) are noise in a batch
  // run's stderr; only Qt's errors get through.
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtCriticalMsg || type == QtFatalMsg)
      std::fprintf(stderr, "posturelab-cli: Qt: %s\n", qPrintable(message));
  });
  static QApplication application(argc, argv);
}

namespace {

Result<std::pair<int, int>> parseSize(const std::string& text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) return fail("--plot-size: expected WIDTHxHEIGHT, got '" + text + "'");
  auto width = parseNumber(text.substr(0, x), "--plot-size width");
  if (!width) return width.failure();
  auto height = parseNumber(text.substr(x + 1), "--plot-size height");
  if (!height) return height.failure();
  if (*width != static_cast<int>(*width) || *height != static_cast<int>(*height))
    return fail("--plot-size: width and height must be whole pixels, got '" + text + "'");
  return std::pair<int, int>{static_cast<int>(*width), static_cast<int>(*height)};
}

}  // namespace

Result<std::shared_ptr<const RunPlotRequest>> readRunPlotRequest(const RunPlotArguments& args,
                                                                 int links) {
  RunPlotRequest request;
  request.figure.page.width = kDefaultPlotWidth;
  request.figure.page.height = kDefaultPlotHeight;
  request.figure.page.dotsPerInch = kDefaultPlotDotsPerInch;
  if (args.formats.empty()) {
    const std::pair<const char*, bool> given[] = {{"--plot-size", !args.size.empty()},
                                                  {"--plot-dpi", !args.dpi.empty()},
                                                  {"--plot-joint", !args.joint.empty()},
                                                  {"--plot-log", args.log}};
    for (const auto& [option, set] : given)
      if (set) return fail(std::string(option) + " needs --plots FORMATS");
    return std::shared_ptr<const RunPlotRequest>();
  }
  std::stringstream list(args.formats);
  std::string name;
  while (std::getline(list, name, ',')) {
    const auto format = widgets::plotFormatFromName(name);
    if (!format) return fail("--plots: unknown format '" + name + "' (png, pdf, svg)");
    bool seen = false;
    for (widgets::PlotFormat f : request.formats) seen = seen || f == *format;
    if (!seen) request.formats.push_back(*format);
  }
  if (request.formats.empty()) return fail("--plots: no format given (png, pdf, svg)");

  if (!args.size.empty()) {
    auto size = parseSize(args.size);
    if (!size) return size.failure();
    request.figure.page.width = size->first;
    request.figure.page.height = size->second;
  }
  if (!args.dpi.empty()) {
    auto dpi = parseNumber(args.dpi, "--plot-dpi");
    if (!dpi) return dpi.failure();
    request.figure.page.dotsPerInch = *dpi;
  }
  if (auto problem = widgets::checkExportOptions(request.figure.page))
    return fail("--plots: " + *problem);
  if (!args.joint.empty() && args.joint != "all") {
    auto joint = parseNumber(args.joint, "--plot-joint");
    if (!joint || *joint != static_cast<int>(*joint) || *joint < 1 || *joint > links)
      return fail("--plot-joint: must be between 1 and " + std::to_string(links) + ", got " + args.joint);
    request.figure.joint = static_cast<int>(*joint) - 1;
  }
  request.figure.logScale = args.log;
  return std::shared_ptr<const RunPlotRequest>(std::make_shared<RunPlotRequest>(std::move(request)));
}

std::vector<std::string> plotFileSuffixes(const RunPlotRequest& request) {
  std::vector<std::string> suffixes;
  for (widgets::PlotFormat format : request.formats) suffixes.push_back(widgets::toSuffix(format).toStdString());
  return suffixes;
}

Result<std::monostate> stageRunPlots(const RunPlotRequest& request,
                                     const std::vector<SimulationRun>& runs, const Scene& scene,
                                     const std::string& directory, StagedFiles& files,
                                     const TimeOptimalTiming* retimed) {
  const ControllerType own = scene.controller.type;
  const std::string& sceneName = scene.name;
  if (request.formats.empty() || runs.empty()) return std::monostate{};
  ensureApplication();
  const std::filesystem::path folder(directory);
  auto stage = [&](const std::string& stem, widgets::PlotFormat format,
                   const Result<QByteArray>& bytes) -> Result<std::monostate> {
    const std::string path =
        (folder / (stem + "." + widgets::toSuffix(format).toStdString())).string();
    if (!bytes) return fail(path + ": " + bytes.error());
    return files.stage(path, std::string(bytes->constData(), static_cast<std::size_t>(bytes->size())));
  };
  for (widgets::PlotFormat format : request.formats) {
    for (const SimulationRun& run : runs) {
      widgets::FigureOptions figure = request.figure;
      figure.limits = widgets::torqueLimitLines(scene);
      figure.page.title = QString::fromStdString(sceneName + " — joint torques, " +
                                                 std::string(toString(run.controller)));
      const std::string stem = "torques-" + std::string(toString(run.controller));
      if (auto staged = stage(stem, format, widgets::renderTorqueFigure(run, format, figure));
          !staged)
        return staged;
    }
    widgets::FigureOptions figure = request.figure;
    figure.page.title = QString::fromStdString(sceneName + " — tracking errors");
    if (auto staged = stage("errors", format,
                            widgets::renderErrorFigure(widgets::inCompareOrder(runs, own), format,
                                                       figure));
        !staged)
      return staged;
    if (retimed != nullptr) {
      widgets::FigureOptions plane = request.figure;
      plane.page.title = QString::fromStdString(sceneName + " — phase plane of the time-optimal timing, T = ") +
                         QString::number(retimed->duration, 'f', 3) + QStringLiteral(" s");
      if (auto staged = stage("phase-plane", format, widgets::renderPhasePlaneFigure(*retimed, format, plane));
          !staged)
        return staged;
    }
  }
  return std::monostate{};
}

}  // namespace posturelab::cli
