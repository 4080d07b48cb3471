// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Where in a scene a check finds something wrong, as types: which quantity (SceneField) and
/// the indices that say which link, joint, waypoint, obstacle, vertex or component. The model
/// reports these and knows no file; a front names them in its own terms (the scene file layer
/// as a JSON pointer of the file: engine/io/scene_validation.hpp).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace posturelab {

/// A quantity of a Scene (engine/model/scene.hpp) that a check can refuse.
enum class SceneField : std::uint8_t {
  LinkCount,       ///< the number of links n
  LinkLength,      ///< L of link `index` [m]
  LinkMass,        ///< m of link `index` [kg]
  LinkInertia,     ///< I of link `index` about its centre of mass [kg·m²]
  LinkFriction,    ///< viscous friction of joint `index` [N·m·s/rad]
  LinkComOffset,   ///< centre of mass of link `index` along it [m]
  ArmLength,       ///< ΣL, the whole arm stretched out [m]
  Arm,             ///< the arm as a whole (its ArmModel)
  Gravity,         ///< g [m/s²]
  Base,            ///< component `axis` of the base position [m]
  Width,           ///< the links' width [m]
  TorqueLimit,     ///< the motors' torque limit; joint `index`'s entry when given [N·m]
  SpeedLimit,      ///< the motors' speed limit; joint `index`'s entry when given [rad/s]
  Waypoints,       ///< the waypoint list as a whole
  Waypoint,        ///< waypoint `index`; component `axis` (a1, a2, α0) when given [rad]
  Duration,        ///< T [s]
  AccelFraction,   ///< the trapezoidal profile's acceleration fraction
  Profile,         ///< the timing profile
  TorqueFraction,  ///< the time-optimal profile's share of the torque limit
  Kp,              ///< the gain; joint `index`'s entry when given
  Kv,              ///< the gain; joint `index`'s entry when given
  TimeStep,        ///< dt [s]
  Substeps,        ///< plant steps per control step
  MassScale,       ///< the plant's mass scale
  TipPayload,      ///< the plant's tip payload [kg]
  PlantArm,        ///< the simulated arm as a whole (the plant's ArmModel)
  Obstacles,       ///< the obstacle list as a whole
  ObstacleCenter,  ///< component `axis` of obstacle `index`'s centre [m]
  ObstacleRadius,  ///< obstacle `index`'s radius [m]
  ObstacleSize,    ///< component `axis` (width, height) of obstacle `index`'s size [m]
  ObstacleAngle,   ///< obstacle `index`'s angle [rad]
  ObstaclePoints,  ///< obstacle `index`'s vertices; vertex `vertex` (component `axis`) when given [m]
};

/// One place in a scene: a field and the indices it needs (all 0-based; unset where the
/// field has none).
struct ModelPath {
  SceneField field = SceneField::LinkCount;
  std::optional<std::size_t> index;   ///< the link, joint, waypoint or obstacle
  std::optional<std::size_t> vertex;  ///< the polygon vertex (ObstaclePoints)
  std::optional<int> axis;            ///< the component of a point or posture (0 = x or a1, …)
  bool operator==(const ModelPath&) const = default;
};

/// What a check refused: where, and why in one line (e.g. "must be a finite number > 0 (got
/// -0.1)"); the reason names no place, so any front can put its own name for `where` before it.
struct SceneFault {
  ModelPath where;
  std::string reason;
  bool operator==(const SceneFault&) const = default;
};

/// The place in the model's own words, for messages of the engine's layers that hold no file,
/// e.g. "link 4 mass", "obstacle 2 centre y", "waypoint 3 alpha0" (indices 1-based).
std::string describePath(const ModelPath& path);

}  // namespace posturelab
