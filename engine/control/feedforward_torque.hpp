// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The parameterized path-tracking torque, paper (13)(14):
///   τ_ff(z, ż, z̈) = μ(z)·z̈ + ν(z, ż),
///   μ(z) = M(q_d)·Jλ·η′(z),   ν(z, ż) = M(q_d)·Jλ·η″(z)·ż² + c(q_d, q̇_d) + g(q_d) + b∘q̇_d,
/// evaluated through inverse dynamics (RNEA) at (q_d, q̇_d, q̈_d) of (11): no M is formed.
/// FeedforwardTable holds τ_ff for every control step of a fixed path and time scaling,
/// computed off-line, as the paper notes the feedforward terms may be — and with it the desired
/// state of every step, so that a run along a fixed path evaluates neither the path, nor
/// q_d = Jλ·η, nor the desired tip, nor RNEA on-line.

#include <cstdint>

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

/// On-line evaluation of τ_ff and its two parts for one arm model (the controller's model).
class FeedforwardTorque {
 public:
  /// @param model the controller's arm model (copied); its size must match the trajectory's.
  /// @param trajectory the desired trajectory τ_ff is evaluated along.
  FeedforwardTorque(ArmModel model, const DesiredTrajectory& trajectory);

  /// τ_ff [N·m] = RNEA(q_d, q̇_d, q̈_d) of a desired state already evaluated. No allocation.
  void torque(const DesiredState& desired, Eigen::Ref<Eigen::VectorXd> tau);
  /// τ_ff(z, ż, z̈) [N·m]. No allocation.
  void torque(double z, double zdot, double zddot, Eigen::Ref<Eigen::VectorXd> tau);
  /// μ(z) = M(q_d(z))·Jλ·η′(z) [N·m·s²] = τ_ff(z, 0, 1) − τ_ff(z, 0, 0).
  void mu(double z, Eigen::Ref<Eigen::VectorXd> out);
  /// ν(z, ż) = τ_ff(z, ż, 0) [N·m].
  void nu(double z, double zdot, Eigen::Ref<Eigen::VectorXd> out);

  const ArmModel& model() const { return model_; }

 private:
  ArmModel model_;
  const DesiredTrajectory& trajectory_;
  DynamicsWorkspace workspace_;
  DesiredState scratch_;
  Eigen::VectorXd other_;
};

/// τ_ff and the desired state at t_k = k·dt for k = 0 … steps (steps + 1 rows), computed once
/// before a run. Each row is what trajectory.evaluate(k·dt) and FeedforwardTorque::torque give
/// on-line, bit for bit (the same calls, made earlier).
class FeedforwardTable {
 public:
  /// Fills the table: row k = the desired state of time k·dt [s] and its τ_ff.
  FeedforwardTable(const ArmModel& model, const DesiredTrajectory& trajectory, double dt, int steps);

  int rows() const { return static_cast<int>(torques_.cols()); }
  int links() const { return static_cast<int>(torques_.rows()); }
  double dt() const { return dt_; }
  /// τ_ff of step k [N·m], size n, 0 ≤ k < rows().
  Eigen::Ref<const Eigen::VectorXd> torque(int k) const { return torques_.col(k); }
  /// The desired state of step k (t = k·dt), into `out` built for n links; no allocation.
  void desired(int k, DesiredState& out) const;

  /// What a table of `links` links and `steps` steps holds [bytes]: (steps + 1)·(4n + 8) doubles.
  static std::uint64_t bytes(int links, int steps);

 private:
  double dt_;
  Eigen::MatrixXd torques_;  ///< n × (steps + 1): τ_ff, one column per step
  Eigen::MatrixXd joints_;   ///< 3n × (steps + 1): q_d, q̇_d, q̈_d stacked, one column per step
  Eigen::Matrix<double, 8, Eigen::Dynamic> scalars_;  ///< z, ż, z̈, λ_d (3), tip_d (2) per step
};

}  // namespace posturelab
