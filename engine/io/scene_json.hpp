// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reading and writing scene files (JSON, UTF-8, format "posturelab-scene" version 1): the one
/// way in for the fronts. Reading is text → document (engine/io/scene_encoding.hpp,
/// engine/io/scene_json_guard.hpp) → SceneFile (engine/io/scene_reader.hpp) → checked
/// (engine/io/scene_validation.hpp); writing is SceneFile → document
/// (engine/io/scene_writer.hpp) → text (engine/io/scene_json_print.hpp). Everything is checked
/// before a scene is returned: one message naming the key as a JSON pointer and the reason;
/// nothing is half-loaded. The `SceneFile` forms keep the file's form and every unknown key
/// (engine/io/scene_file.hpp) and write them back; the `Scene` forms drop them on reading and
/// write the default form. Doubles are printed with round-trip precision, so load → save → load
/// gives an equal scene, bit for bit.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json_fwd.hpp>

#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"
#include "posturelab/io/scene_validation.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {

/// A look at a parsed, valid scene just before a time-optimal one is retimed — the slow part of
/// reading it, (2n + 1)²·N pairs of bounds (retimePairs): a reason to stop (the read then fails
/// with it), or nullopt to go on. The workbench refuses there what it could not retime at every
/// edit, before it spends seconds on it (app/gui/document/workbench_retime.hpp).
using BeforeRetime = std::function<std::optional<std::string>(const Scene&)>;

/// Parses scene text. Malformed JSON: "malformed JSON at line L, column C: <reason>"; invalid
/// content: "<JSON pointer>: <reason>", e.g. "/path/waypoints/2: expected 3 numbers, got 2".
/// Obstacle k of the file (0-based) gets Obstacle::id k + 1.
Result<SceneFile> parseSceneFile(std::string_view text, const BeforeRetime& beforeRetime = {});
/// The scene alone (form and unknown keys dropped).
Result<Scene> parseScene(std::string_view text);
/// Same from an already parsed document (ordered, so unknown keys keep their order).
Result<SceneFile> parseSceneFileDocument(const nlohmann::ordered_json& document,
                                         const BeforeRetime& beforeRetime = {});
Result<Scene> parseSceneDocument(const nlohmann::ordered_json& document);
/// Reads and parses a file; messages are prefixed with the path ("x.json: /arm/links: …").
Result<SceneFile> readSceneFile(const std::string& path, const BeforeRetime& beforeRetime = {});
/// The scene of a file alone (form and unknown keys dropped).
Result<Scene> loadSceneFile(const std::string& path);

/// The scene as a JSON document (2-space indented, trailing newline), keys in the format's
/// order, defaults written out, in the file's form, its unknown keys appended to their objects
/// (an obstacle's by its id).
std::string sceneToJson(const SceneFile& file);
/// A bare scene: the default form, no unknown keys.
std::string sceneToJson(const Scene& scene);
/// Writes atomically (writeFileAtomically, engine/core/atomic_file.hpp): a temporary file in
/// the same folder, flushed to disk, renamed over `path`, the folder flushed. On any failure
/// `path` is untouched and the temporary is removed.
Result<std::monostate> saveSceneFile(const SceneFile& file, const std::string& path);
Result<std::monostate> saveSceneFile(const Scene& scene, const std::string& path);

}  // namespace posturelab
