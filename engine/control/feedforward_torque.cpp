// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/feedforward_torque.hpp"

#include <cassert>
#include <utility>

#include "posturelab/dynamics/inverse_dynamics.hpp"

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
    : dt_(dt),
      torques_(model.links(), steps + 1),
      joints_(3 * model.links(), steps + 1),
      scalars_(8, steps + 1) {
  const int n = model.links();
  FeedforwardTorque feedforward(model, trajectory);
  DesiredState desired(n);
  for (int k = 0; k <= steps; ++k) {
    trajectory.evaluate(k * dt, desired);
    feedforward.torque(desired, torques_.col(k));
    joints_.col(k).segment(0, n) = desired.q;
    joints_.col(k).segment(n, n) = desired.qd;
    joints_.col(k).segment(2 * n, n) = desired.qdd;
    scalars_.col(k) << desired.z, desired.zdot, desired.zddot, desired.lambda, desired.tip;
  }
}

void FeedforwardTable::desired(int k, DesiredState& out) const {
  const int n = links();
  const auto scalars = scalars_.col(k);
  out.t = k * dt_;
  out.z = scalars[0];
  out.zdot = scalars[1];
  out.zddot = scalars[2];
  out.lambda = scalars.segment<3>(3);
  out.tip = scalars.segment<2>(6);
  out.q = joints_.col(k).segment(0, n);
  out.qd = joints_.col(k).segment(n, n);
  out.qdd = joints_.col(k).segment(2 * n, n);
}

std::uint64_t FeedforwardTable::bytes(int links, int steps) {
  const auto rows = static_cast<std::uint64_t>(steps < 0 ? 0 : steps) + 1;
  const auto n = static_cast<std::uint64_t>(links < 0 ? 0 : links);
  return rows * (4 * n + 8) * sizeof(double);
}

}  // namespace posturelab
