// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A scene as a scene-file document (its text: engine/io/scene_json_print.hpp): the keys in
/// the format's order, defaults written out, links and the plant model
/// written as the file gave them (SceneFileForm), the file's unknown keys appended to their
/// objects (an obstacle's by its id).

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_file.hpp"

namespace posturelab {

/// The document of `scene` in `form`, with `extras` put back.
nlohmann::ordered_json sceneDocument(const Scene& scene, const SceneFileForm& form, const SceneExtras& extras);

}  // namespace posturelab
