// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/world/obstacle_geometry.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "posturelab/world/convex_decomposition.hpp"
#include "posturelab/core/message_text.hpp"

namespace posturelab {
namespace {

std::string label(const Obstacle& obstacle, std::size_t index) {
  std::string text = "obstacle " + std::to_string(index + 1);
  if (!obstacle.name.empty()) text += " (\"" + printableText(obstacle.name) + "\")";
  return text;
}

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

Result<std::vector<ConvexPiece>> convexPieces(const std::vector<Obstacle>& obstacles) {
  std::vector<ConvexPiece> pieces;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle& obstacle = obstacles[k];
    const int index = static_cast<int>(k);
    if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) {
      if (!circle->center.allFinite()) return fail(label(obstacle, k) + ": circle centre is not finite");
      if (!positive(circle->radius)) {
        return fail(label(obstacle, k) + ": circle radius must be positive and finite (got " +
                    formatNumber(circle->radius) + ")");
      }
      ConvexPiece piece;
      piece.obstacle = index;
      piece.isCircle = true;
      piece.center = circle->center;
      piece.radius = circle->radius;
      pieces.push_back(std::move(piece));
    } else if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
      if (!box->center.allFinite()) return fail(label(obstacle, k) + ": box centre is not finite");
      if (!positive(box->size.x()) || !positive(box->size.y())) {
        return fail(label(obstacle, k) + ": box size must be positive and finite (got " +
                    formatNumber(box->size.x()) + " x " + formatNumber(box->size.y()) + ")");
      }
      if (!std::isfinite(box->angle)) return fail(label(obstacle, k) + ": box angle is not finite");
      // corners c + R(angle)·(±w/2, ±h/2), counter-clockwise
      const double c = std::cos(box->angle);
      const double s = std::sin(box->angle);
      const double hx = 0.5 * box->size.x();
      const double hy = 0.5 * box->size.y();
      ConvexPiece piece;
      piece.obstacle = index;
      const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      for (const auto& corner : corners) {
        piece.vertices.push_back(box->center +
                                 Eigen::Vector2d(c * corner[0] - s * corner[1], s * corner[0] + c * corner[1]));
      }
      pieces.push_back(std::move(piece));
    } else {
      const auto& polygon = std::get<PolygonObstacle>(obstacle.shape);
      auto parts = convexDecomposition(polygon.points, kMaxConvexPieceVertices);
      if (!parts) return fail(label(obstacle, k) + ": " + parts.error());
      for (auto& part : *parts) {
        ConvexPiece piece;
        piece.obstacle = index;
        piece.vertices = std::move(part);
        pieces.push_back(std::move(piece));
      }
    }
  }
  return pieces;
}

}  // namespace posturelab
