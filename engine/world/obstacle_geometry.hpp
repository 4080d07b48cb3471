// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Obstacles as convex pieces: what the Box2D world and plant turn into shapes. A circle is
/// one disc, a box one rotated rectangle, a polygon one convex part if it is convex with at
/// most 8 vertices (b2_maxPolygonVertices), otherwise its convex decomposition. No Box2D here.

#include <vector>

#include <Eigen/Core>

#include "posturelab/model/obstacle.hpp"
#include "posturelab/core/result.hpp"

namespace posturelab {

/// Most vertices of one convex piece (Box2D's b2_maxPolygonVertices).
inline constexpr int kMaxConvexPieceVertices = 8;

/// One convex piece of an obstacle, in world coordinates [m].
struct ConvexPiece {
  int obstacle = 0;                       ///< index of the obstacle it belongs to (0-based)
  bool isCircle = false;                  ///< a disc (center, radius) or a polygon (vertices)
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< disc centre [m]
  double radius = 0.0;                    ///< disc radius [m]
  std::vector<Eigen::Vector2d> vertices;  ///< counter-clockwise convex polygon, 3…8 vertices [m]
};

/// The convex pieces of every obstacle, in obstacle order. Refuses a non-positive or non-finite
/// radius or size, a non-finite centre or angle, and polygons convexDecomposition refuses; the
/// message names the obstacle (1-based, and its name if it has one).
Result<std::vector<ConvexPiece>> convexPieces(const std::vector<Obstacle>& obstacles);

}  // namespace posturelab
