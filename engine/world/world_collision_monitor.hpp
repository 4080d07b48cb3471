// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The simulation's CollisionMonitor seam answered by the Box2D World: each trace row the
/// simulation hands over q, the monitor returns the first link (from the base) whose capsule
/// touches an obstacle, with the obstacle's name. Self-contact is not an obstacle collision
/// and is not reported here (World::query reports it).

#include <optional>
#include <string>
#include <vector>

#include "posturelab/plant/collision_monitor.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab {

struct Scene;

/// CollisionMonitor backed by a World; one per simulation (it owns a workspace, not thread-safe).
class WorldCollisionMonitor final : public CollisionMonitor {
 public:
  /// @param world the obstacles, watched for contact with the arm;
  /// @param obstacleNames one per obstacle of the world; an empty name is reported as
  /// "obstacle <k>" (1-based).
  WorldCollisionMonitor(World world, const std::vector<std::string>& obstacleNames);
  /// The scene's world (World::fromScene) and obstacle names.
  static Result<WorldCollisionMonitor> fromScene(const Scene& scene);

  /// First contact at q [rad] (size n), link 1-based; allocates only when there is a contact.
  std::optional<Collision> firstCollision(const Eigen::Ref<const Eigen::VectorXd>& q) override;
  /// World::obstacleContactPoints at q.
  void contacts(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<ContactPoint>& out) override;
  /// World::firstObstacleContactAt(joints) found one (q unused); no allocation.
  bool collidesAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::Matrix2Xd>& joints) override;
  /// World::obstacleContactPointsAt(joints) (q unused).
  void contactsAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::Matrix2Xd>& joints,
                  std::vector<ContactPoint>& out) override;

  const World& world() const { return world_; }

 private:
  World world_;
  WorldWorkspace workspace_;
  std::vector<std::string> names_;
};

}  // namespace posturelab
