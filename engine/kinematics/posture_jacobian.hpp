// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The discretization (6): a posture λ fixes the joint angles q = Jλ·λ of an n-link arm whose
/// links are laid along the serpenoid curve, each pointing along α at its midpoint.

#include <Eigen/Core>

#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"

namespace posturelab {

/// The constant linear map between the posture space and the joint space of one arm.
/// For link midpoints s_i (arc length [m]) on a curve of length ℓ = Σ L_i:
///   q_1 = α(s_1),  q_i = α(s_i) − α(s_{i−1})   (relative joint angles [rad]),
/// which for equal links L = ℓ/n is the paper's (6) and Jλ of section 4.1.
class PostureJacobian {
 public:
  /// Equal links: n ≥ 1 links of length `linkLength` [m] > 0.
  PostureJacobian(int links, double linkLength);
  /// Per-link lengths [m], all > 0, size n ≥ 1.
  explicit PostureJacobian(const Eigen::VectorXd& linkLengths);
  /// Validating factories: fail naming the link (1-based) whose length is not positive and
  /// finite, or a link count below 1. (The constructors assume valid input.)
  static Result<PostureJacobian> create(int links, double linkLength);
  static Result<PostureJacobian> create(const Eigen::VectorXd& linkLengths);

  int links() const { return static_cast<int>(jacobian_.rows()); }
  /// Curve length ℓ = Σ L_i [m].
  double curveLength() const { return curveLength_; }
  /// Link lengths [m], size n.
  const Eigen::VectorXd& linkLengths() const { return linkLengths_; }
  /// Jλ ∈ ℝ^{n×3}, constant: column j is ∂q/∂λ_j.
  const Eigen::MatrixX3d& jacobian() const { return jacobian_; }
  /// Jλ⁺ ∈ ℝ^{3×n}, the Moore–Penrose pseudo-inverse (least squares on the curve).
  const Eigen::Matrix3Xd& pseudoInverse() const { return pseudoInverse_; }

  /// q = Jλ·λ [rad], size n.
  Eigen::VectorXd jointAngles(const Posture& lambda) const;
  /// Same, into a preallocated vector of size n (no allocation).
  void jointAngles(const Posture& lambda, Eigen::Ref<Eigen::VectorXd> q) const;
  /// λ = Jλ⁺·q: the posture nearest (least squares) to the joint vector q [rad].
  Posture posture(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// ‖q − Jλ·Jλ⁺·q‖ [rad]: how far q is off the curve (0 for q on it).
  double residual(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  void build();
  Eigen::VectorXd linkLengths_;
  double curveLength_ = 0.0;
  Eigen::MatrixX3d jacobian_;
  Eigen::Matrix3Xd pseudoInverse_;
};

}  // namespace posturelab
