// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/obstacle_edit.hpp"

#include <type_traits>
#include <variant>

namespace posturelab::gui {

ObstacleEditKind classifyObstacleEdit(const Obstacle& before, const Obstacle& after) {
  if (const auto* b = std::get_if<CircleObstacle>(&before.shape)) {
    const auto* a = std::get_if<CircleObstacle>(&after.shape);
    return a != nullptr && a->radius != b->radius ? ObstacleEditKind::Resize
                                                  : ObstacleEditKind::Move;
  }
  if (const auto* b = std::get_if<BoxObstacle>(&before.shape)) {
    const auto* a = std::get_if<BoxObstacle>(&after.shape);
    if (a == nullptr) return ObstacleEditKind::Move;
    if (a->angle != b->angle) return ObstacleEditKind::Rotate;
    return a->size != b->size ? ObstacleEditKind::Resize : ObstacleEditKind::Move;
  }
  const auto* b = std::get_if<PolygonObstacle>(&before.shape);
  const auto* a = std::get_if<PolygonObstacle>(&after.shape);
  if (a == nullptr || b == nullptr || a->points.size() != b->points.size() || b->points.empty())
    return ObstacleEditKind::Move;
  // A move shifts every vertex by the same vector; anything else moved one vertex.
  const Eigen::Vector2d shift = a->points[0] - b->points[0];
  for (std::size_t k = 1; k < a->points.size(); ++k)
    if ((a->points[k] - b->points[k] - shift).norm() > 1e-12) return ObstacleEditKind::MoveVertex;
  return ObstacleEditKind::Move;
}

Obstacle shiftedObstacle(Obstacle obstacle, const Eigen::Vector2d& offset) {
  std::visit(
      [&](auto& shape) {
        using Shape = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<Shape, PolygonObstacle>) {
          for (auto& point : shape.points) point += offset;
        } else {
          shape.center += offset;
        }
      },
      obstacle.shape);
  return obstacle;
}

}  // namespace posturelab::gui
