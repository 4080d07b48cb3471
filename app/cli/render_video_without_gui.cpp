// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// `render` in a build without the GUI libraries (POSTURELAB_BUILD_GUI=OFF): frames are drawn
/// by the workbench's workspace painter, which this build does not have, so it is refused
/// before anything runs. posturelab-cli of a GUI build hands `render` to its helper first.

#include "app/cli/render_video.hpp"

#include "app/cli/run_plots.hpp"

namespace posturelab::cli {

Result<std::monostate> checkRenderRequest(const RenderRequest&) { return fail(std::string("render ") + kPlotsNeedGui); }

Result<std::monostate> renderVideo(const Scene&, const SceneRuns&, const RenderRequest&, const std::function<void(int, int)>&) {
  return fail(std::string("render ") + kPlotsNeedGui);
}

}  // namespace posturelab::cli
