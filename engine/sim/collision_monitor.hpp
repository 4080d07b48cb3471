// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The seam through which the simulation asks "does the arm touch an obstacle?" each step.
/// The rigid plant knows nothing of obstacles; the Box2D world implements this interface.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/sim/contact.hpp"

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
};

}  // namespace posturelab
