// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A scene as its file gave it: the Scene (physics and settings, engine/model/scene.hpp) and,
/// beside it, what only the file knows: how it wrote what the scene holds (SceneFileForm) and
/// every key that version 1 does not know (SceneExtras), so that saving writes the file back
/// as it was. The reading and writing of files: engine/io/scene_json.hpp.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "posturelab/model/obstacle.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {

/// The `format` value of every scene file.
inline constexpr std::string_view kSceneFormat = "posturelab-scene";
/// The only version this build reads and writes.
inline constexpr int kSceneVersion = 1;

/// How `arm.links` was written: a count with `link_length`/`link_mass`/`inertia`, or an
/// array of per-link objects `{ "length", "mass", "inertia", "com_offset", "friction" }`.
enum class LinksForm {
  Uniform,  ///< "links": n, "link_length": L, "link_mass": m — all links equal
  PerLink,  ///< "links": [ {…}, … ]
};

/// How a file wrote what the Scene holds, where version 1 allows more than one way.
struct SceneFileForm {
  /// How `arm.links` is written back. Uniform is written per link anyway if the links differ.
  LinksForm links = LinksForm::Uniform;
  /// The file had "plant_model": written back then, or when it is not the default.
  bool plantModelGiven = false;
  bool operator==(const SceneFileForm&) const = default;
};

/// True when `arm`'s links are written as a count: the form says Uniform and the links are
/// still all equal, with no centre of mass given (the count form has no key for one).
bool writesLinksAsCount(const SceneArm& arm, LinksForm form);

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

/// A scene, the form of its file and the file's unknown keys. Converts from a bare Scene
/// (default form, no unknown keys), so whatever takes a SceneFile takes a Scene too.
struct SceneFile {
  SceneFile() = default;
  SceneFile(Scene scene, SceneFileForm form = {}, SceneExtras extras = {})  // NOLINT(google-explicit-constructor)
      : scene(std::move(scene)), form(form), extras(std::move(extras)) {}

  Scene scene;
  SceneFileForm form;
  SceneExtras extras;
  bool operator==(const SceneFile&) const = default;
};

}  // namespace posturelab
