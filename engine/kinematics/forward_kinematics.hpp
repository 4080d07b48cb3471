// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Forward kinematics of the planar serial arm: relative joint angles to joint positions.

#include <Eigen/Core>

namespace posturelab {

/// Joint positions of the arm [m], a 2×(n+1) matrix: column 0 is the base, column i the
/// end of link i, column n the tip. Link i has absolute angle θ_i = q_1 + … + q_i [rad].
/// @param linkLengths L_i [m], size n; @param q relative joint angles [rad], size n;
/// @param base base position [m]; @param joints output, resized only if its size is wrong.
void jointPositions(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector2d& base,
                    Eigen::Matrix2Xd& joints);

/// The tip position [m] alone, without allocation.
Eigen::Vector2d tipPosition(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Vector2d& base = Eigen::Vector2d::Zero());

/// ∂tip/∂q ∈ ℝ^{2×n} [m/rad]: column j = the tip's velocity per unit rate of joint j.
Eigen::Matrix2Xd tipJacobian(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                             const Eigen::Ref<const Eigen::VectorXd>& q);

/// Same, into a preallocated 2×n matrix (no allocation), O(n) [m/rad].
void tipJacobian(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                 const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::Matrix2Xd> jacobian);

}  // namespace posturelab
