// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/desired_trajectory.hpp"

#include <utility>

#include "posturelab/kinematics/forward_kinematics.hpp"

namespace posturelab {

DesiredState::DesiredState(int links)
    : q(Eigen::VectorXd::Zero(links)),
      qd(Eigen::VectorXd::Zero(links)),
      qdd(Eigen::VectorXd::Zero(links)) {}

DesiredTrajectory::DesiredTrajectory(PostureJacobian map, PosturePath path, TimeScaling timing,
                                     Eigen::Vector2d base)
    : map_(std::move(map)), path_(std::move(path)), timing_(timing), base_(base) {}

void DesiredTrajectory::evaluate(double t, DesiredState& out) const {
  const TimePoint time = timing_.evaluate(t);
  out.t = t;
  evaluateAt(time.z, time.zdot, time.zddot, out);
}

void DesiredTrajectory::evaluateAt(double z, double zdot, double zddot, DesiredState& out) const {
  const PathPoint point = path_.evaluate(z);
  const Eigen::MatrixX3d& J = map_.jacobian();
  out.z = z;
  out.zdot = zdot;
  out.zddot = zddot;
  out.lambda = point.eta;
  // q_d = Jλ η, q̇_d = Jλ η′ ż, q̈_d = Jλ (η′ z̈ + η″ ż²).
  const Posture rate = point.deta * zdot;
  const Posture acceleration = point.deta * zddot + point.ddeta * (zdot * zdot);
  out.q.noalias() = J * point.eta;
  out.qd.noalias() = J * rate;
  out.qdd.noalias() = J * acceleration;
  out.tip = tipPosition(map_.linkLengths(), out.q, base_);
}

}  // namespace posturelab
