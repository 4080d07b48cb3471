// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Mechanical energy of the planar arm, O(n).

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

/// Kinetic energy ½·q̇ᵀ·M(q)·q̇ [J] at joint angles q [rad] (relative), velocities qd [rad/s].
double kineticEnergy(const ArmModel& model, DynamicsWorkspace& workspace,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Gravitational potential energy Σ m_i·g·y_i [J] of the link centres of mass, gravity along −y,
/// base at height 0; zero when model.gravity() is zero.
double potentialEnergy(const ArmModel& model, DynamicsWorkspace& workspace,
                       const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace posturelab
