// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The seam through which the simulation asks "does the arm touch an obstacle?" each step.
/// The rigid plant knows nothing of obstacles; the Box2D world implements this interface.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "posturelab/plant/contact.hpp"

namespace posturelab {

/// One contact between the arm and an obstacle.
struct Collision {
  int link = 0;          ///< 1-based link index
  std::string obstacle;  ///< the obstacle's name, or "obstacle <k>" (1-based) when it has none
};

/// Answers, for a joint vector, the first link (from the base) that overlaps an obstacle.
class CollisionMonitor {
 public:
  virtual ~CollisionMonitor() = default;
  /// The first collision at joint angles q [rad] (relative, size n), or none. Called once per
  /// trace row; it should not allocate when there is no collision.
  virtual std::optional<Collision> firstCollision(const Eigen::Ref<const Eigen::VectorXd>& q) = 0;
  /// Every arm–obstacle contact at q (where, which link and obstacle; no force), replacing
  /// `out`'s contents. Asked only for rows where firstCollision found one. Default: none known.
  virtual void contacts(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<ContactPoint>& out) {
    static_cast<void>(q);
    out.clear();
  }

  /// What the simulation asks every trace row, for an arm already placed: whether some link
  /// touches an obstacle at q [rad] (size n), given also its joint positions relative to the
  /// base `joints` [m], 2×(n+1) (engine/sim/arm_pose.hpp), so that a monitor need not redo the
  /// forward kinematics. Must equal firstCollision(q).has_value(); must not allocate.
  /// Default: firstCollision(q).
  virtual bool collidesAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::Matrix2Xd>& joints) {
    static_cast<void>(joints);
    return firstCollision(q).has_value();
  }
  /// contacts(q, out) for an arm already placed (as collidesAt); allocates only if `out`
  /// lacks capacity. Default: contacts(q, out).
  virtual void contactsAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::Matrix2Xd>& joints,
                          std::vector<ContactPoint>& out) {
    static_cast<void>(joints);
    contacts(q, out);
  }
};

}  // namespace posturelab
