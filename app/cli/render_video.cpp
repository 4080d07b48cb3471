// SPDX-License-Identifier: GPL-3.0-or-later
// `render` in the helper: the runs drawn by the workbench's workspace painter on Qt's
// offscreen platform and encoded in process (app/gui/export/run_video.hpp).
#include "app/cli/render_video.hpp"

#include "app/cli/output_file.hpp"
#include "app/cli/run_plots.hpp"
#include "app/gui/export/run_video.hpp"

namespace posturelab::cli {
namespace {

gui::RunVideoOptions optionsOf(const RenderRequest& request) {
  gui::RunVideoOptions options;
  options.format = gui::runVideoFormatOf(extensionOf(request.out)).value_or(gui::RunVideoFormat::Png);
  options.size = QSize(request.width, request.height);
  options.fps = request.fps;
  options.speed = request.speed;
  options.at = request.at;
  return options;
}

}  // namespace

Result<std::monostate> checkRenderRequest(const RenderRequest& request) {
  return gui::checkRunVideoOptions(optionsOf(request));
}

Result<std::monostate> renderVideo(const Scene& scene, const SceneRuns& runs, const RenderRequest& request,
                                   const std::function<void(int, int)>& progress) {
  ensureApplication();
  gui::RunVideoSource source;
  source.scene = &scene;
  source.world = runs.world;
  for (const SimulationRun& run : runs.runs) source.runs.push_back(&run);
  RunControl control;
  control.progress = progress;
  return gui::writeRunVideo(request.out, source, optionsOf(request), control);
}

}  // namespace posturelab::cli
