// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab-cli stability … --plots png,pdf,svg`: one heat map of ρ(Kp, Kv) per integrator,
/// drawn by the workbench's stability plot widget on Qt's offscreen platform. A build without
/// the GUI libraries (POSTURELAB_BUILD_GUI=OFF, stability_plots_without_gui.cpp) refuses
/// --plots before anything runs or is written.

#include <string>
#include <vector>

#include "posturelab/core/atomic_file.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/stability_map.hpp"

namespace posturelab::cli {

/// The file suffixes of a `--plots` list ("png,svg" → {"png", "svg"}); empty for an empty
/// list. Fails naming the unknown format, or, without the GUI libraries, on any format.
Result<std::vector<std::string>> readStabilityPlotFormats(const std::string& list);

/// Draws each map and stages DIR/stability-<integrator>.<suffix> into `files` for every
/// suffix; the scene's own gains are marked when they are uniform over the joints.
Result<std::monostate> stageStabilityPlots(const std::vector<StabilityMap>& maps, const Scene& scene,
                                           const std::vector<std::string>& suffixes, bool logarithmic,
                                           const std::string& directory, StagedFiles& files);

}  // namespace posturelab::cli
