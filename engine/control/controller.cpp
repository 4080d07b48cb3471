// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/controller.hpp"

#include <cassert>
#include <utility>

#include "posturelab/dynamics/inverse_dynamics.hpp"

namespace posturelab {

Controller::Controller(ArmModel model, ControllerType type, Eigen::VectorXd kp, Eigen::VectorXd kv)
    : model_(std::move(model)),
      type_(type),
      kp_(std::move(kp)),
      kv_(std::move(kv)),
      workspace_(model_),
      command_(Eigen::VectorXd::Zero(model_.links())) {
  assert(kp_.size() == model_.links() && kv_.size() == model_.links());
}

void Controller::torque(const DesiredState& desired, const Eigen::Ref<const Eigen::VectorXd>& tauFf,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau) {
  switch (type_) {
    case ControllerType::Feedforward:
      // τ = τ_ff + Kv(q̇_d − q̇) + Kp(q_d − q)
      tau = tauFf.array() + kv_.array() * (desired.qd - qd).array() +
            kp_.array() * (desired.q - q).array();
      return;
    case ControllerType::Pd:
      // τ = Kv(q̇_d − q̇) + Kp(q_d − q)
      tau = kv_.array() * (desired.qd - qd).array() + kp_.array() * (desired.q - q).array();
      return;
    case ControllerType::OpenLoop:
      tau = tauFf;
      return;
    case ControllerType::ComputedTorque:
      // a = q̈_d + Kv ė + Kp e;  τ = M(q) a + c(q, q̇) + g(q) + b∘q̇ = RNEA(q, q̇, a).
      command_ = desired.qdd.array() + kv_.array() * (desired.qd - qd).array() +
                 kp_.array() * (desired.q - q).array();
      inverseDynamics(model_, workspace_, q, qd, command_, tau);
      return;
  }
}

}  // namespace posturelab
