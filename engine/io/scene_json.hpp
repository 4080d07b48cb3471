// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reading and writing scene files (JSON, UTF-8, DESIGN.md section 4, format
/// "posturelab-scene" version 1). Everything is checked before a Scene is returned: one
/// message naming the key as a JSON pointer and the reason; nothing is half-loaded.
/// Writing keeps every unknown key the scene was read with and prints doubles with
/// round-trip precision, so load → save → load gives an equal Scene, bit for bit.

#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json_fwd.hpp>

#include "engine/core/result.hpp"
#include "engine/model/scene.hpp"

namespace posturelab {

/// The `format` value of every scene file.
inline constexpr std::string_view kSceneFormat = "posturelab-scene";
/// The only version this build reads and writes.
inline constexpr int kSceneVersion = 1;

/// Parses scene text. Malformed JSON: "line L, column C: <reason>"; invalid content:
/// "<JSON pointer>: <reason>", e.g. "/path/waypoints/2: expected 3 numbers, got 2".
Result<Scene> parseScene(std::string_view text);
/// Same from an already parsed document (ordered, so unknown keys keep their order).
Result<Scene> parseSceneDocument(const nlohmann::ordered_json& document);
/// Reads and parses a file; messages are prefixed with the path ("x.json: /arm/links: …").
Result<Scene> loadSceneFile(const std::string& path);

/// The scene as a JSON document (2-space indented, trailing newline), DESIGN.md key order,
/// defaults written out, unknown keys appended to their objects.
std::string sceneToJson(const Scene& scene);
/// Writes atomically: a temporary file in the same folder, flushed to disk (fsync), then
/// renamed over `path`. On any failure `path` is untouched and the temporary is removed.
Result<std::monostate> saveSceneFile(const Scene& scene, const std::string& path);

}  // namespace posturelab
