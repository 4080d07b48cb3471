// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// How big a time-optimal scene the workbench times. The workbench retimes a time-optimal
/// scene on the GUI thread at every edit and every frame of a waypoint drag (SceneDocument,
/// SceneEditCommand): the backward pass compares (2n + 1)²·N pairs of bounds
/// (retimePairs, about 3 ns each), which is 2 ms for the paper's 10 links but 1 s for 300 and
/// 5 s for 700 at N = 1000, a frozen window at every step of a spin box (monkey seed 23).
/// The workbench refuses an edit that would make a scene it must retime bigger than
/// kWorkbenchRetimePairs, up front and with the reason; posturelab-cli retime times any scene
/// the engine accepts.

#include <optional>

#include <QString>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::gui {

/// Most pairs of bounds a retiming on the GUI thread may compare: about 30 ms in a release
/// build, 49 links at the default grid of 1000 intervals [-].
inline constexpr double kWorkbenchRetimePairs = 1e7;

/// Most links of a time-optimal scene the workbench times at the default grid.
int workbenchRetimeLinks();

/// The check readSceneFile makes before it retimes a file the workbench opens (a File ▸ Open,
/// the scene named on the command line, a recovered autosave): workbenchRetimeRefusal, so a
/// time-optimal file of too many links is refused in microseconds instead of timed for seconds
/// on the GUI thread.
BeforeRetime workbenchBeforeRetime();

/// Why the workbench does not take `scene` (the scene an edit would make): time-optimal with
/// more than workbenchRetimeLinks() links; nullopt when it does.
std::optional<QString> workbenchRetimeRefusal(const Scene& scene);

}  // namespace posturelab::gui
