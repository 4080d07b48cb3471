// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Joint-space bias forces of the planar arm: everything in τ that does not depend on q̈.

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

/// h = c(q, q̇) + g(q) + b∘q̇ [N·m], size n: Coriolis and centrifugal, gravity and viscous
/// friction torques at joint angles q [rad] (relative) and velocities qd [rad/s], so that
/// τ = M(q)·q̈ + h. O(n) (inverse dynamics with q̈ = 0).
void biasForces(const ArmModel& model, DynamicsWorkspace& workspace,
                const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> h);

}  // namespace posturelab
