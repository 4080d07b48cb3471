// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/kinematics/forward_kinematics.hpp"

#include <cmath>

#include "posturelab/kinematics/link_directions.hpp"

namespace posturelab {

void jointPositions(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector2d& base,
                    Eigen::Matrix2Xd& joints) {
  const Eigen::Index n = q.size();
  if (joints.cols() != n + 1) joints.resize(2, n + 1);
  // p_0 = base, θ_i = θ_{i−1} + q_i, p_i = p_{i−1} + L_i·(cos θ_i, sin θ_i)
  joints.col(0) = base;
  forEachLinkDirection(q, [&](int i, double c, double s) {
    joints.col(i + 1) = joints.col(i) + linkLengths[i] * Eigen::Vector2d(c, s);
  });
}

Eigen::Vector2d tipPosition(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                            const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector2d& base) {
  // tip = base + Σ_i L_i·(cos θ_i, sin θ_i)
  double x = base.x();
  double y = base.y();
  forEachLinkDirection(q, [&](int i, double c, double s) {
    x += linkLengths[i] * c;
    y += linkLengths[i] * s;
  });
  return {x, y};
}

void tipJacobian(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                 const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::Matrix2Xd> jacobian) {
  // ∂tip/∂q_j = Σ_{k≥j} L_k·(−sin θ_k, cos θ_k): suffix sums from the tip back, O(n)
  const Eigen::Index n = q.size();
  double theta = q.sum();
  Eigen::Vector2d suffix = Eigen::Vector2d::Zero();
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    suffix += linkLengths[j] * Eigen::Vector2d(-std::sin(theta), std::cos(theta));
    jacobian.col(j) = suffix;
    theta -= q[j];
  }
}

Eigen::Matrix2Xd tipJacobian(const Eigen::Ref<const Eigen::VectorXd>& linkLengths,
                             const Eigen::Ref<const Eigen::VectorXd>& q) {
  Eigen::Matrix2Xd jacobian(2, q.size());
  tipJacobian(linkLengths, q, jacobian);
  return jacobian;
}

}  // namespace posturelab
