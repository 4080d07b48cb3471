// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reading and writing scene files (JSON, UTF-8, docs/design.md section 4, format
/// "posturelab-scene" version 1). Everything is checked before a Scene is returned: one
/// message naming the key as a JSON pointer and the reason; nothing is half-loaded.
/// The `SceneFile` forms keep every unknown key of the file (engine/io/scene_file.hpp) and
/// write them back; the `Scene` forms drop them on reading and write none. Doubles are printed
/// with round-trip precision, so load → save → load gives an equal scene, bit for bit.

#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json_fwd.hpp>

#include "engine/core/result.hpp"
#include "engine/io/scene_file.hpp"
#include "engine/model/scene.hpp"

namespace posturelab {

/// The `format` value of every scene file.
inline constexpr std::string_view kSceneFormat = "posturelab-scene";
/// The only version this build reads and writes.
inline constexpr int kSceneVersion = 1;

/// Parses scene text. Malformed JSON: "line L, column C: <reason>"; invalid content:
/// "<JSON pointer>: <reason>", e.g. "/path/waypoints/2: expected 3 numbers, got 2".
/// Obstacle k of the file (0-based) gets Obstacle::id k + 1.
Result<SceneFile> parseSceneFile(std::string_view text);
/// The scene alone (unknown keys dropped).
Result<Scene> parseScene(std::string_view text);
/// Same from an already parsed document (ordered, so unknown keys keep their order).
Result<SceneFile> parseSceneFileDocument(const nlohmann::ordered_json& document);
Result<Scene> parseSceneDocument(const nlohmann::ordered_json& document);
/// Reads and parses a file; messages are prefixed with the path ("x.json: /arm/links: …").
Result<SceneFile> readSceneFile(const std::string& path);
/// The scene of a file alone (unknown keys dropped).
Result<Scene> loadSceneFile(const std::string& path);

/// The scene as a JSON document (2-space indented, trailing newline), docs/design.md key order,
/// defaults written out, `extras` appended to their objects (an obstacle's by its id).
std::string sceneToJson(const Scene& scene, const SceneExtras& extras = {});
std::string sceneToJson(const SceneFile& file);
/// Writes atomically (writeFileAtomically, engine/core/atomic_file.hpp): a temporary file in
/// the same folder, flushed to disk, renamed over `path`, the folder flushed. On any failure
/// `path` is untouched and the temporary is removed.
Result<std::monostate> saveSceneFile(const SceneFile& file, const std::string& path);
Result<std::monostate> saveSceneFile(const Scene& scene, const std::string& path);

}  // namespace posturelab
