// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/world/world_collision_monitor.hpp"

#include "posturelab/model/scene.hpp"

namespace posturelab {

WorldCollisionMonitor::WorldCollisionMonitor(World world, const std::vector<std::string>& obstacleNames)
    : world_(std::move(world)), workspace_(world_) {
  names_.reserve(static_cast<std::size_t>(world_.obstacles()));
  for (int k = 0; k < world_.obstacles(); ++k) {
    const bool named = k < static_cast<int>(obstacleNames.size()) && !obstacleNames[k].empty();
    names_.push_back(named ? obstacleNames[k] : "obstacle " + std::to_string(k + 1));
  }
}

Result<WorldCollisionMonitor> WorldCollisionMonitor::fromScene(const Scene& scene) {
  auto world = World::fromScene(scene);
  if (!world) return world.failure();
  std::vector<std::string> names;
  names.reserve(scene.obstacles.size());
  for (const Obstacle& obstacle : scene.obstacles) names.push_back(obstacle.name);
  return WorldCollisionMonitor(std::move(*world), names);
}

std::optional<Collision> WorldCollisionMonitor::firstCollision(const Eigen::Ref<const Eigen::VectorXd>& q) {
  const std::optional<ObstacleContact> contact = world_.firstObstacleContact(q, workspace_);
  if (!contact) return std::nullopt;
  return Collision{contact->link + 1, names_[static_cast<std::size_t>(contact->obstacle)]};
}

}  // namespace posturelab

namespace posturelab {

void WorldCollisionMonitor::contacts(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<ContactPoint>& out) {
  world_.obstacleContactPoints(q, workspace_, out);
}

bool WorldCollisionMonitor::collidesAt(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::Matrix2Xd>& joints) {
  static_cast<void>(q);
  return world_.firstObstacleContactAt(joints, workspace_).has_value();
}

void WorldCollisionMonitor::contactsAt(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::Matrix2Xd>& joints, std::vector<ContactPoint>& out) {
  static_cast<void>(q);
  world_.obstacleContactPointsAt(joints, workspace_, out);
}

}  // namespace posturelab
