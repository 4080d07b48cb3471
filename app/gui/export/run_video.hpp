// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A run (or several runs of one scene) as a video, an animated GIF or one PNG frame, for
/// `posturelab-cli render` and File ▸ Export ▸ Video…. A frame is the workspace as the
/// workbench draws it at that playback time (PlaybackFrameBuilder + renderWorkspaceImage, the
/// code of File ▸ Export ▸ Workspace image, the view fitted to the scene) above a caption line:
/// scene, controller, t and the tip error. Several runs are shown side by side in a grid
/// (2 × 2 for the four controllers), each panel its own workspace with the same view: four
/// arms in one view hide each other where they agree, which is where the comparison matters.
///
/// Timing: frame k shows run time t = k·speed/fps; N = ⌊T·fps/speed⌋ + 1 frames for a run of
/// duration T (the longest run's; a shorter run stays at its last row). Frames are rendered
/// and encoded one at a time: memory does not grow with the run's length.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <QImage>
#include <QSize>

#include "posturelab/core/result.hpp"
#include "posturelab/core/run_control.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab::gui {

enum class RunVideoFormat { Mp4, Webm, Gif, Png };

/// The format named by a file extension ("mp4", "webm", "gif", "png"; lower case), or none.
std::optional<RunVideoFormat> runVideoFormatOf(const std::string& extension);

inline constexpr int kMinVideoSide = 16;
inline constexpr int kMaxVideoWidth = 3840;
inline constexpr int kMaxVideoHeight = 2160;
inline constexpr double kMinVideoFps = 1.0;
inline constexpr double kMaxVideoFps = 120.0;
inline constexpr double kMinVideoSpeed = 0.01;
inline constexpr double kMaxVideoSpeed = 100.0;

struct RunVideoOptions {
  RunVideoFormat format = RunVideoFormat::Mp4;
  QSize size{1280, 720};  ///< frame size [px]; even for mp4 and webm
  double fps = 30.0;      ///< frames per second of the file
  double speed = 1.0;     ///< run seconds per second of the file
  double at = 0.0;        ///< Png only: the run time shown [s]
};

/// Why the options cannot be rendered (one line naming the option), or nothing.
Result<std::monostate> checkRunVideoOptions(const RunVideoOptions& options);

/// What is shown: runs of one scene, drawn in order.
struct RunVideoSource {
  const Scene* scene = nullptr;
  std::vector<const SimulationRun*> runs;  ///< ≥ 1, with their traces in memory
  std::shared_ptr<const World> world;      ///< the scene's collision world (contacts); may be null
};

/// Frames of a video of `source` with `options` (1 for a PNG).
int runVideoFrameCount(const RunVideoSource& source, const RunVideoOptions& options);

/// Renders `source` into `path` (written atomically: a temporary renamed into place; nothing
/// is left on failure or cancel). `control`: progress (frames done, frames) after each frame;
/// the cancel flag read before each frame (stops with a Cancelled failure). Fails naming the
/// file or the option.
Result<std::monostate> writeRunVideo(const std::string& path, const RunVideoSource& source, const RunVideoOptions& options,
                                     const RunControl& control = {});

}  // namespace posturelab::gui
