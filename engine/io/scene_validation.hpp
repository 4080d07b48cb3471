// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene check (checkScene, engine/model/scene_check.hpp) in the words of the scene file:
/// the model's place of a fault (ModelPath) becomes the JSON pointer of the key that holds it in
/// a file of the given form, and the message is "<JSON pointer>: <reason>", e.g.
/// "/obstacles/1/radius: must be a finite number > 0 (got -0.1)". Used on every scene read
/// (parseSceneFile) and on every scene the workbench, the command line or Python edits.

#include <string>
#include <variant>

#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"
#include "posturelab/model/model_path.hpp"
#include "posturelab/model/scene_edit.hpp"

namespace posturelab {

/// The JSON pointer of `path` in a file that writes `arm`'s links in `form`: a link's
/// quantity is "/arm/links/3/mass" per link, or "/arm/link_mass" when the links are written as
/// a count (writesLinksAsCount).
std::string jsonPointer(const ModelPath& path, const SceneArm& arm, LinksForm form);

/// Checks `scene` as a file of `form` would hold it; the message is as described above.
Result<std::monostate> validateSceneFile(const Scene& scene, const SceneFileForm& form = {});
Result<std::monostate> validateSceneFile(const SceneFile& file);

/// The file's scene with `edit` applied and checked (checkSceneEdit, withSceneEdit and
/// checkScene, engine/model/scene_edit.hpp), or why not in the file's words; nothing else changes.
Result<Scene> applySceneEdit(const SceneFile& file, const SceneEdit& edit);

}  // namespace posturelab
