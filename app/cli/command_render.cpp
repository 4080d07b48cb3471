// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli render: runs a scene and writes it as a video (.mp4 H.264, .webm VP9), an
// animated .gif, or one frame as .png (--at T); drawn by the helper (app/cli/render_video.hpp).
#include <memory>
#include <optional>
#include <ostream>
#include <regex>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/kept_runs.hpp"
#include "app/cli/output_file.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/render_video.hpp"

namespace posturelab::cli {
namespace {

struct RenderOptions {
  std::string scenePath;
  std::string controller;   ///< a controller name, "all", or empty: the scene's own
  std::string size = "1280x720";
  std::optional<double> at;
  std::string memoryLimit;
  bool progress = false;
  RenderRequest request;
};

int render(RenderOptions& parsed, const CommandIo& io) {
  std::ostream& err = io.err;
  auto badInput = [&err](const std::string& reason) {
    err << "posturelab-cli render: " << reason << "\n";
    return kExitBadInput;
  };
  RenderRequest& request = parsed.request;
  if (auto checked = checkOutputFile(request.out, {"mp4", "webm", "gif", "png"}); !checked) return badInput(checked.error());
  const bool png = extensionOf(request.out) == "png";
  if (png && !parsed.at) return badInput("--out " + request.out + ": a .png is one frame; give its time with --at T");
  if (!png && parsed.at) return badInput("--at: one frame is written as .png, not ." + extensionOf(request.out));
  request.at = parsed.at.value_or(0.0);
  std::smatch size;
  if (!std::regex_match(parsed.size, size, std::regex("([0-9]{1,5})x([0-9]{1,5})")))
    return badInput("--size " + parsed.size + ": give the frame size as WIDTHxHEIGHT, e.g. 1280x720");
  request.width = std::stoi(size[1]);
  request.height = std::stoi(size[2]);
  if (auto checked = checkRenderRequest(request); !checked) return badInput(checked.error());

  auto scene = loadSceneArgument(parsed.scenePath, io.in);
  if (!scene) return badInput(scene.error());
  const auto controllers = controllersOf(parsed.controller, *scene);
  if (!controllers) return badInput(controllers.error());
  ProgressLine progress(err, "render", progressWanted(parsed.progress, err));
  // the simulation is the first 10 % of the line, the frames the rest
  auto ran = runKeepingTraces(*scene, *controllers, memoryLimitOf(parsed.memoryLimit), parsed.scenePath,
                              [&progress](int done, int total) { progress.update(0.1 * done / std::max(1, total)); });
  if (!ran) {
    err << "posturelab-cli render: " << ran.error() << "\n";
    return exitCodeOf(ran.failure().kind);
  }
  auto rendered = renderVideo(*scene, *ran, request, [&progress](int done, int total) {
    progress.update(0.1 + 0.9 * done / std::max(1, total));
  });
  if (!rendered) {
    err << "posturelab-cli render: " << rendered.error() << "\n";
    return exitCodeOf(rendered.failure().kind);
  }
  progress.finish();
  return unfinishedRunsExit(ran->runs, "posturelab-cli render", err);
}

}  // namespace

CommandAction defineRender(CLI::App& command) {
  auto options = std::make_shared<RenderOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--out", options->request.out,
                     "the file: .mp4 (H.264), .webm (VP9), .gif, or .png (one frame, with --at)")
      ->option_text("FILE")
      ->required();
  addControllerOption(command, options->controller);
  command.add_option("--size", options->size, "frame size in pixels (even sides for .mp4 and .webm)")
      ->option_text("WxH")
      ->default_str("1280x720");
  command.add_option("--fps", options->request.fps, "frames per second of the file, 1 … 120")
      ->option_text("F")
      ->default_str("30")
      ->check(finiteNumber());
  command.add_option("--speed", options->request.speed, "run seconds per second of the file (2: twice as fast), 0.01 … 100")
      ->option_text("S")
      ->default_str("1")
      ->check(finiteNumber());
  command.add_option("--at", options->at, "write the one frame at run time T [s] (.png)")
      ->option_text("T")
      ->check(nonNegativeNumber());
  addMemoryLimitOption(command, options->memoryLimit);
  addProgressOption(command, options->progress);
  command.footer(
      "Each frame is the workspace as the workbench draws it, with a caption: scene, controller, t and "
      "the tip error; with --controller all the four runs side by side. Written atomically; an "
      "interrupted render leaves nothing.");
  return [options](const CommandIo& io) { return render(*options, io); };
}

}  // namespace posturelab::cli
