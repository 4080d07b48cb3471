// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Joint-space inertia matrix of the planar arm by the composite-rigid-body algorithm, O(n²).

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

/// M(q) [kg·m²], n×n, symmetric positive definite, at joint angles q [rad] (relative).
/// M must already be n×n; it is written, never allocated.
void massMatrix(const ArmModel& model, DynamicsWorkspace& workspace,
                const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> M);

}  // namespace posturelab
