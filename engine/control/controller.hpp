// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The control laws compared in the paper (section 4.2, Fig. 7) plus computed torque:
/// with e = q_d − q, ė = q̇_d − q̇ and diagonal per-joint gains Kp, Kv,
/// - Feedforward (15):  τ = τ_ff + Kv·ė + Kp·e
/// - Pd:                τ = Kv·ė + Kp·e
/// - OpenLoop:          τ = τ_ff
/// - ComputedTorque:    τ = M(q)(q̈_d + Kv·ė + Kp·e) + c(q, q̇) + g(q) + b∘q̇, evaluated as
///                      RNEA(q, q̇, q̈_d + Kv·ė + Kp·e) at the actual state (no M formed);
///                      here Kp [1/s²] and Kv [1/s] are the gains of ë + Kv·ė + Kp·e = 0.

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// One control law with its gains and the controller's model of the arm. Allocation-free.
class Controller {
 public:
  /// @param model the controller's arm model (copied; used by computed torque);
  /// @param type the control law;
  /// @param kp, kv per-joint gains, size n.
  Controller(ArmModel model, ControllerType type, Eigen::VectorXd kp, Eigen::VectorXd kv);

  ControllerType type() const { return type_; }
  /// Whether the law uses τ_ff (feedforward and open loop).
  bool usesFeedforward() const {
    return type_ == ControllerType::Feedforward || type_ == ControllerType::OpenLoop;
  }
  const Eigen::VectorXd& kp() const { return kp_; }
  const Eigen::VectorXd& kv() const { return kv_; }

  /// Joint torques tau [N·m] for the desired state, the feedforward torque tauFf [N·m]
  /// (ignored unless usesFeedforward()), and the measured q [rad], qd [rad/s]. All size n.
  void torque(const DesiredState& desired, const Eigen::Ref<const Eigen::VectorXd>& tauFf,
              const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau);

 private:
  ArmModel model_;
  ControllerType type_;
  Eigen::VectorXd kp_, kv_;
  DynamicsWorkspace workspace_;
  Eigen::VectorXd command_;  ///< q̈ commanded by computed torque [rad/s²]
};

}  // namespace posturelab
