// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/control/feedforward_torque.hpp"

#include <cassert>
#include <utility>

#include "engine/dynamics/inverse_dynamics.hpp"

namespace posturelab {

FeedforwardTorque::FeedforwardTorque(ArmModel model, const DesiredTrajectory& trajectory)
    : model_(std::move(model)),
      trajectory_(trajectory),
      workspace_(model_),
      scratch_(model_.links()),
      other_(Eigen::VectorXd::Zero(model_.links())) {
  assert(trajectory.links() == model_.links());
}

void FeedforwardTorque::torque(const DesiredState& desired, Eigen::Ref<Eigen::VectorXd> tau) {
  // τ_ff = M(q_d) q̈_d + c(q_d, q̇_d) + g(q_d) + b∘q̇_d.
  inverseDynamics(model_, workspace_, desired.q, desired.qd, desired.qdd, tau);
}

void FeedforwardTorque::torque(double z, double zdot, double zddot, Eigen::Ref<Eigen::VectorXd> tau) {
  trajectory_.evaluateAt(z, zdot, zddot, scratch_);
  torque(scratch_, tau);
}

void FeedforwardTorque::mu(double z, Eigen::Ref<Eigen::VectorXd> out) {
  // μ = τ_ff(z, 0, 1) − τ_ff(z, 0, 0): with ż = 0, q̈_d = Jλ η′ z̈ and c = b∘q̇ = 0, so the
  // difference is M(q_d) Jλ η′ (gravity cancels).
  torque(z, 0.0, 1.0, out);
  torque(z, 0.0, 0.0, other_);
  out -= other_;
}

void FeedforwardTorque::nu(double z, double zdot, Eigen::Ref<Eigen::VectorXd> out) {
  torque(z, zdot, 0.0, out);
}

FeedforwardTable::FeedforwardTable(const ArmModel& model, const DesiredTrajectory& trajectory,
                                   double dt, int steps)
    : dt_(dt), torques_(model.links(), steps + 1) {
  FeedforwardTorque feedforward(model, trajectory);
  DesiredState desired(model.links());
  for (int k = 0; k <= steps; ++k) {
    trajectory.evaluate(k * dt, desired);
    feedforward.torque(desired, torques_.col(k));
  }
}

}  // namespace posturelab
