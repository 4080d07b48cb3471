// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The desired joint trajectory of a posture path driven by a time scaling, paper (11):
///   q_d = Jλ·η(z),  q̇_d = Jλ·η′(z)·ż,  q̈_d = Jλ·(η′(z)·z̈ + η″(z)·ż²).
/// (The paper's (11) prints J̇λ where Jλ is meant: Jλ is constant, J̇λ = 0.)

#include <Eigen/Core>

#include "posturelab/core/posture.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/control/time_scaling.hpp"

namespace posturelab {

/// Everything desired at one instant. Vectors are sized once (n) and overwritten.
struct DesiredState {
  explicit DesiredState(int links = 0);

  double t = 0.0;      ///< time [s]
  double z = 0.0;      ///< path parameter z_d [-]
  double zdot = 0.0;   ///< ż_d [1/s]
  double zddot = 0.0;  ///< z̈_d [1/s²]
  Posture lambda = Posture::Zero();  ///< λ_d = η(z_d) [rad]
  Eigen::VectorXd q;    ///< q_d [rad], size n
  Eigen::VectorXd qd;   ///< q̇_d [rad/s], size n
  Eigen::VectorXd qdd;  ///< q̈_d [rad/s²], size n
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();  ///< tip of the arm at q_d, world frame [m]
};

/// q_d(t), q̇_d(t), q̈_d(t) for one arm, path and time scaling. Keeps copies; allocation-free
/// evaluation.
class DesiredTrajectory {
 public:
  /// @param map the arm's Jλ; @param path η(z); @param timing z(t); @param base arm base [m].
  DesiredTrajectory(PostureJacobian map, PosturePath path, TimeScaling timing,
                    Eigen::Vector2d base = Eigen::Vector2d::Zero());

  int links() const { return map_.links(); }
  const PostureJacobian& postureMap() const { return map_; }
  const PosturePath& path() const { return path_; }
  const TimeScaling& timing() const { return timing_; }
  const Eigen::Vector2d& base() const { return base_; }

  /// Desired state at time t [s]; `out` must have been built for n links.
  void evaluate(double t, DesiredState& out) const;
  /// Same at given (z, ż, z̈) (out.t is left unchanged).
  void evaluateAt(double z, double zdot, double zddot, DesiredState& out) const;

 private:
  PostureJacobian map_;
  PosturePath path_;
  TimeScaling timing_;
  Eigen::Vector2d base_;
};

}  // namespace posturelab
