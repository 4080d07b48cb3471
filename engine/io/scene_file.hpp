// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A scene as its file gave it: the Scene (physics and settings) and, beside it, every key of
/// the file that version 1 does not know, so that saving writes them back where they were.
/// The Scene itself knows nothing of them (engine/model/scene.hpp); reading and writing:
/// engine/io/scene_json.hpp.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/obstacle.hpp"
#include "engine/model/scene.hpp"

namespace posturelab {

/// Members of one JSON object that version 1 does not know, kept in file order as
/// (key, JSON text of the value) and written back unchanged on save.
struct ExtraKeys {
  std::vector<std::pair<std::string, std::string>> members;
  bool empty() const { return members.empty(); }
  bool operator==(const ExtraKeys&) const = default;
};

/// The unknown keys of every object of a scene file.
struct SceneExtras {
  ExtraKeys document;    ///< top level
  ExtraKeys arm;         ///< "arm"
  /// Each per-link object of "arm.links", base to tip; links past the end have none (a
  /// shorter list is the same as one padded with empty entries). Only per-link arms write them.
  std::vector<ExtraKeys> links;
  ExtraKeys path;        ///< "path"
  ExtraKeys timing;      ///< "timing"
  ExtraKeys controller;  ///< "controller"
  ExtraKeys simulation;  ///< "simulation"
  ExtraKeys plantModel;  ///< "plant_model" (written back only if there are any or it was given)
  /// Each obstacle's, under its Obstacle::id: an obstacle keeps its keys through edits, moves in
  /// the list, deletion and undo; obstacles without an entry (made since) have none.
  std::map<ObstacleId, ExtraKeys> obstacles;

  /// The entry of link i (0-based), or none.
  const ExtraKeys* link(std::size_t i) const {
    return i < links.size() && !links[i].empty() ? &links[i] : nullptr;
  }
  /// The entry of the obstacle with this id, or none.
  const ExtraKeys* obstacle(ObstacleId id) const {
    const auto found = obstacles.find(id);
    return found == obstacles.end() || found->second.empty() ? nullptr : &found->second;
  }
  /// The reader stores no empty entries, so equal extras compare equal member by member.
  bool operator==(const SceneExtras&) const = default;
};

/// A scene and the unknown keys of its file. Converts from a bare Scene (no unknown keys), so
/// whatever takes a SceneFile takes a Scene too.
struct SceneFile {
  SceneFile() = default;
  SceneFile(Scene scene, SceneExtras extras = {}) : scene(std::move(scene)), extras(std::move(extras)) {}  // NOLINT(google-explicit-constructor)

  Scene scene;
  SceneExtras extras;
  bool operator==(const SceneFile&) const = default;
};

}  // namespace posturelab
