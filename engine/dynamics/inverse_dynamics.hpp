// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Inverse dynamics of the planar arm by the recursive Newton–Euler algorithm, O(n).

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

/// τ = M(q)·q̈ + c(q, q̇) + g(q) + b∘q̇: the joint torques [N·m] that produce the joint
/// accelerations qdd [rad/s²] at joint angles q [rad] (relative) and velocities qd [rad/s].
/// All vectors have size n = model.links(); tau is written, never allocated.
void inverseDynamics(const ArmModel& model, DynamicsWorkspace& workspace,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                     const Eigen::Ref<const Eigen::VectorXd>& qdd, Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace posturelab
