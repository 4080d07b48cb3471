// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/kinematics/posture_jacobian.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/SVD>

namespace posturelab {

PostureJacobian::PostureJacobian(int links, double linkLength)
    : linkLengths_(Eigen::VectorXd::Constant(links < 1 ? 1 : links, linkLength)) {
  build();
}

PostureJacobian::PostureJacobian(const Eigen::VectorXd& linkLengths) : linkLengths_(linkLengths) {
  if (linkLengths_.size() == 0) linkLengths_ = Eigen::VectorXd::Ones(1);
  build();
}

Result<PostureJacobian> PostureJacobian::create(int links, double linkLength) {
  if (links < 1) return fail("an arm needs at least 1 link (got " + std::to_string(links) + ")");
  return create(Eigen::VectorXd::Constant(links, linkLength));
}

Result<PostureJacobian> PostureJacobian::create(const Eigen::VectorXd& linkLengths) {
  if (linkLengths.size() < 1) return fail("an arm needs at least 1 link (got 0)");
  for (Eigen::Index i = 0; i < linkLengths.size(); ++i)
    if (!std::isfinite(linkLengths[i]) || linkLengths[i] <= 0.0)
      return fail("link " + std::to_string(i + 1) + ": length must be positive and finite (got " +
                  std::to_string(linkLengths[i]) + " m)");
  return PostureJacobian(linkLengths);
}

void PostureJacobian::build() {
  const Eigen::Index n = linkLengths_.size();
  curveLength_ = linkLengths_.sum();
  const double omega = 2.0 * std::numbers::pi / curveLength_;
  // α(s) = α0 + a1·sin(ωs) + a2·(1 − cos(ωs)), ω = 2π/ℓ, is linear in λ with gradient
  // g(s) = (sin(ωs), 1 − cos(ωs), 1). Row i of Jλ is g(s_i) − g(s_{i−1}) (row 1: g(s_1)),
  // s_i the midpoint of link i.
  jacobian_.resize(n, 3);
  double start = 0.0;
  Eigen::RowVector3d previous = Eigen::RowVector3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double midpoint = start + 0.5 * linkLengths_[i];
    const double phase = omega * midpoint;
    const Eigen::RowVector3d gradient(std::sin(phase), 1.0 - std::cos(phase), 1.0);
    jacobian_.row(i) = gradient - previous;
    previous = gradient;
    start += linkLengths_[i];
  }
  // For equal links the difference rows are formed in closed form, as printed in the
  // paper's section 4.1: sin(π(2i−1)/n) − sin(π(2i−3)/n), cos(π(2i−3)/n) − cos(π(2i−1)/n),
  // which avoids the cancellation of subtracting two rounded gradients.
  if ((linkLengths_.array() == linkLengths_[0]).all()) {
    const double step = std::numbers::pi / static_cast<double>(n);
    jacobian_(0, 0) = std::sin(step);
    jacobian_(0, 1) = 1.0 - std::cos(step);
    for (Eigen::Index i = 1; i < n; ++i) {
      // sin a − sin b = 2·cos((a+b)/2)·sin((a−b)/2), cos b − cos a = 2·sin((a+b)/2)·sin((a−b)/2)
      const double centre = step * static_cast<double>(2 * i);  // (a+b)/2 with a = π(2i+1)/n
      jacobian_(i, 0) = 2.0 * std::cos(centre) * std::sin(step);
      jacobian_(i, 1) = 2.0 * std::sin(centre) * std::sin(step);
    }
  }
  // Jλ⁺ = V·Σ⁺·Uᵀ from the thin SVD; singular values below the rank threshold are dropped,
  // so for n = 1 (rank 1) and n = 2 (rank 2) this is still the Moore–Penrose inverse.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double threshold =
      sigma[0] * static_cast<double>(std::max<Eigen::Index>(n, 3)) * Eigen::NumTraits<double>::epsilon();
  // Thin SVD: min(n, 3) singular values, V is 3×min(n, 3), U is n×min(n, 3).
  Eigen::VectorXd inverseSigma = Eigen::VectorXd::Zero(sigma.size());
  for (Eigen::Index k = 0; k < sigma.size(); ++k)
    if (sigma[k] > threshold) inverseSigma[k] = 1.0 / sigma[k];
  pseudoInverse_ = svd.matrixV() * inverseSigma.asDiagonal() * svd.matrixU().transpose();
}

Eigen::VectorXd PostureJacobian::jointAngles(const Posture& lambda) const {
  Eigen::VectorXd q(links());
  jointAngles(lambda, q);
  return q;
}

void PostureJacobian::jointAngles(const Posture& lambda, Eigen::Ref<Eigen::VectorXd> q) const {
  // q = Jλ·λ
  q.noalias() = jacobian_ * lambda;
}

Posture PostureJacobian::posture(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  // λ = Jλ⁺·q
  return pseudoInverse_ * q;
}

double PostureJacobian::residual(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  // ‖q − Jλ·Jλ⁺·q‖, evaluated row by row without a temporary of size n
  const Posture lambda = posture(q);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double difference = q[i] - jacobian_.row(i).dot(lambda);
    sum += difference * difference;
  }
  return std::sqrt(sum);
}

}  // namespace posturelab
