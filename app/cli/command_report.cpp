// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli report: runs a scene and writes its interactive replay, one HTML file
// (engine/io/replay_report.hpp).
#include <memory>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/kept_runs.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/progress_line.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/io/replay_report.hpp"
#include "posturelab/io/scene_json.hpp"

namespace posturelab::cli {
namespace {

struct ReportOptions {
  std::string scenePath;
  std::string outPath;
  std::string controller;   ///< a controller name, "all", or empty: the scene's own
  std::string memoryLimit;  ///< empty: the default budget
  bool progress = false;
};

int report(const ReportOptions& parsed, const CommandIo& io) {
  std::ostream& err = io.err;
  auto badInput = [&err](const std::string& reason) {
    err << "posturelab-cli report: " << reason << "\n";
    return kExitBadInput;
  };
  if (auto checked = checkOutputFile(parsed.outPath, {"html", "htm"}); !checked) return badInput(checked.error());
  auto file = loadSceneFileArgument(parsed.scenePath, io.in);
  if (!file) return badInput(file.error());
  const Scene& scene = file->scene;
  const auto controllers = controllersOf(parsed.controller, scene);
  if (!controllers) return badInput(controllers.error());
  // A page too large for a browser is refused before anything runs.
  const std::string sceneText = sceneToJson(*file);
  if (auto fits = checkReplayPageSize(scene, static_cast<int>(controllers->size()), sceneText.size()); !fits)
    return badInput(fits.error() + (controllers->size() > 1 ? " (--controller NAME replays one)" : ""));
  ProgressLine progress(err, "report", progressWanted(parsed.progress, err));
  auto ran = runKeepingTraces(scene, *controllers, memoryLimitOf(parsed.memoryLimit), parsed.scenePath,
                              [&progress](int done, int total) { progress.update(done, total); });
  if (!ran) {
    err << "posturelab-cli report: " << ran.error() << "\n";
    return exitCodeOf(ran.failure().kind);
  }
  progress.finish();

  ReplayReportInput input;
  input.scene = &scene;
  input.sceneText = sceneText;
  input.version = POSTURELAB_VERSION;
  for (const SimulationRun& run : ran->runs) input.runs.push_back(&run);
  auto page = replayReportHtml(input);
  if (!page) return badInput(page.error());
  if (auto written = writeFileAtomically(parsed.outPath, *page); !written) {
    err << "posturelab-cli report: " << written.error() << "\n";
    return kExitFailure;
  }
  // A run that did not finish is in the report as far as it went; the exit status says so.
  return unfinishedRunsExit(ran->runs, "posturelab-cli report", err);
}

}  // namespace

CommandAction defineReport(CLI::App& command) {
  auto options = std::make_shared<ReportOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--out", options->outPath, "the replay to write: one .html file that needs nothing else")
      ->option_text("RUN.html")
      ->required();
  addControllerOption(command, options->controller);
  addMemoryLimitOption(command, options->memoryLimit);
  addProgressOption(command, options->progress);
  command.footer(
      "Runs the scene and writes an interactive replay: the arm animated with its obstacles, desired "
      "ghost and tip trails, play/pause, time slider and speed, the torque and tip-error plots, the "
      "summary and the scene. Open it in a browser; RUN.html#t=4.2 opens at t = 4.2 s.");
  return [options](const CommandIo& io) { return report(*options, io); };
}

}  // namespace posturelab::cli
