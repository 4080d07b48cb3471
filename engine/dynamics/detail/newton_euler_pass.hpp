// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Internal: the recursive Newton–Euler pass shared by inverseDynamics and biasForces.

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab::detail {

/// τ = M(q)·q̈ + c(q, q̇) + g(q) + b∘q̇ on raw arrays of size n; qdd == nullptr means q̈ = 0.
void newtonEulerPass(const ArmModel& model, DynamicsWorkspace& workspace, const double* q,
                     const double* qd, const double* qdd, double* tau);

}  // namespace posturelab::detail
