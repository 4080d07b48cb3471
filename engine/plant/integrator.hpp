// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One step of a second-order system q̈ = f(q, q̇) with the input (the joint torque) held
/// over the step: explicit Euler (the paper's), semi-implicit Euler and classic RK4.

#include <Eigen/Core>

#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// A second-order ODE q̈ = f(q, q̇): for a plant, the forward dynamics under the held torque.
class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;
  /// Writes q̈ [rad/s²] at q [rad], q̇ [rad/s]; all vectors of the same size. No allocation.
  virtual void acceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                            Eigen::Ref<Eigen::VectorXd> qdd) = 0;
};

/// Scratch vectors for the integrators (RK4 needs four stages); sized once, reused.
class IntegratorWorkspace {
 public:
  /// Buffers for a state of `size` coordinates.
  explicit IntegratorWorkspace(int size);
  int size() const { return static_cast<int>(qdd.size()); }

  Eigen::VectorXd qdd;                   ///< q̈ of the current stage
  Eigen::VectorXd stageQ, stageQd;       ///< RK4 intermediate state
  Eigen::VectorXd sumQ, sumQd;           ///< RK4 weighted sums of the stage slopes
};

/// Advances (q, q̇) by one step of length dt [s] in place:
/// - Euler:              q⁺ = q + dt·q̇,  q̇⁺ = q̇ + dt·f(q, q̇)              (first order)
/// - SemiImplicitEuler:  q̇⁺ = q̇ + dt·f(q, q̇),  q⁺ = q + dt·q̇⁺           (first order, symplectic)
/// - Rk4:                the classic four-stage Runge–Kutta on x = (q, q̇)  (fourth order)
/// No allocation; the workspace must have the size of q.
void integrateStep(IntegratorType type, SecondOrderSystem& system, Eigen::Ref<Eigen::VectorXd> q,
                   Eigen::Ref<Eigen::VectorXd> qd, double dt, IntegratorWorkspace& workspace);

}  // namespace posturelab
