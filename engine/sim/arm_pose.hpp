// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The arm's geometry at one joint vector, computed once per trace row and shared by the tip
/// error and the collision checks (one forward kinematics instead of two):
///   θ_i = q_1 + … + q_i,  p_0 = 0,  p_i = p_{i−1} + L_i·(cos θ_i, sin θ_i)   (relative to the base),
///   tip = base + Σ_i L_i·(cos θ_i, sin θ_i)                               (world frame).
/// Each sum is accumulated in the order tipPosition() and jointPositions() use, with the same
/// cos θ_i and sin θ_i (forEachLinkDirection, engine/kinematics/link_directions.hpp), so both
/// results are bit for bit theirs (engine/kinematics/forward_kinematics.hpp) — only the
/// trigonometry is shared.

#include <Eigen/Core>

namespace posturelab {

/// Joint positions and tip of an n-link arm at one q. Sized once; computeArmPose() overwrites.
struct ArmPose {
  explicit ArmPose(int links = 0);
  /// p_0 … p_n relative to the base [m], 2×(n+1): what World places its link capsules on.
  Eigen::Matrix2Xd joints;
  /// The tip in the world frame [m] (= tipPosition(L, q, base)).
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();
};

/// Fills `pose` for link lengths L [m] (size n), relative joint angles q [rad] (size n) and
/// the base [m]. No allocation when `pose` was built for n links.
void computeArmPose(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector2d& base, ArmPose& pose);

}  // namespace posturelab
