// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Static obstacles of a scene, as the user defines them, in metres
/// in the world frame (the arm's base frame is the world frame shifted by `arm.base`).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace posturelab {

/// A disc.
struct CircleObstacle {
  Eigen::Vector2d center{0.3, 0.25};  ///< [m]
  double radius = 0.05;               ///< [m] > 0
  bool operator==(const CircleObstacle&) const = default;
};

/// A rectangle of full side lengths `size`, rotated by `angle` about its centre.
struct BoxObstacle {
  Eigen::Vector2d center{0.5, -0.2};  ///< [m]
  Eigen::Vector2d size{0.1, 0.06};    ///< full width and height [m], both > 0
  double angle = 0.0;                 ///< counter-clockwise [rad]
  bool operator==(const BoxObstacle&) const = default;
};

/// A simple polygon, vertices in order (either orientation). Convex polygons of up to 8
/// vertices map to one Box2D shape; others are split into convex parts by the world.
struct PolygonObstacle {
  std::vector<Eigen::Vector2d> points;  ///< ≥ 3 vertices [m]
  bool operator==(const PolygonObstacle&) const = default;
};

/// Which obstacle an obstacle is, however the list is edited: the reader numbers the obstacles
/// of a file 1, 2, … in its order; None for an obstacle made since. The file layer keeps the
/// obstacle's unknown keys under it (engine/io/scene_file.hpp), so they follow the obstacle
/// through edits, deletions and undo however the list is reordered.
enum class ObstacleId : std::uint32_t { None = 0 };

/// One obstacle of the scene.
struct Obstacle {
  std::variant<CircleObstacle, BoxObstacle, PolygonObstacle> shape;
  std::string name;  ///< optional label shown in the GUI and in collision reports
  ObstacleId id = ObstacleId::None;  ///< see ObstacleId; no part of the geometry
  bool operator==(const Obstacle&) const = default;
};

}  // namespace posturelab
