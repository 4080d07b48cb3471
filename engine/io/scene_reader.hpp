// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The second step of reading a scene file: the parsed document (engine/io/scene_json_guard.hpp)
/// to a SceneFile. Every known key is typed (numbers finite, integers whole, names from their
/// lists, arrays no longer than a scene may be); what the file leaves out takes its default;
/// every unknown key is kept (SceneExtras) and the way the file wrote what it gave is recorded
/// (SceneFileForm). Ranges and consistency are checkScene's (engine/model/scene_check.hpp).

#include <nlohmann/json.hpp>

#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"

namespace posturelab {

/// The scene file `document` describes, or the first thing wrong with it as
/// "<JSON pointer>: <reason>", e.g. "/path/waypoints/2: expected 3 numbers, got 2".
/// Obstacle k of the file (0-based) gets Obstacle::id k + 1.
Result<SceneFile> readSceneDocument(const nlohmann::ordered_json& document);

}  // namespace posturelab
