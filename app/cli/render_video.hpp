// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab-cli render`'s drawing and encoding (app/gui/export/run_video.hpp): done by the
/// helper posturelab-cli-full, which has the workspace painter and the FFmpeg libraries
/// (app/cli/helper_hand_over.hpp); a build without the GUI libraries refuses it
/// (render_video_without_gui.cpp).

#include <functional>
#include <string>
#include <variant>

#include "posturelab/core/result.hpp"
#include "posturelab/run/run_scene.hpp"

namespace posturelab::cli {

/// What `render` was asked for, as given.
struct RenderRequest {
  std::string out;        ///< the file; its extension picks the format (mp4, webm, gif, png)
  int width = 1280;       ///< [px]
  int height = 720;       ///< [px]
  double fps = 30.0;      ///< frames per second of the file
  double speed = 1.0;     ///< run seconds per second of the file
  double at = 0.0;        ///< the run time of a .png [s]
};

/// Refuses what the renderer cannot do (size, fps, speed out of range; odd sides for a video).
Result<std::monostate> checkRenderRequest(const RenderRequest& request);
/// Renders the runs of `scene` into request.out; `progress(done, total)` after each frame.
Result<std::monostate> renderVideo(const Scene& scene, const SceneRuns& runs, const RenderRequest& request,
                                   const std::function<void(int, int)>& progress);

}  // namespace posturelab::cli
