// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Forward dynamics of the planar arm by the articulated-body algorithm, O(n); M is never formed.

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

/// q̈ = M(q)⁻¹·(τ − c(q, q̇) − g(q) − b∘q̇): joint accelerations qdd [rad/s²] under joint
/// torques tau [N·m] at joint angles q [rad] (relative) and velocities qd [rad/s].
/// All vectors have size n = model.links(); qdd is written, never allocated.
void forwardDynamics(const ArmModel& model, DynamicsWorkspace& workspace,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                     const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> qdd);

}  // namespace posturelab
