// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The posture path η(z) ∈ ℝ³, z ∈ [0, 1], through the scene's waypoints (paper section 5:
/// q_d = Jλ·η(z), q̇_d = Jλ·η′·ż, q̈_d = Jλ·(η′·z̈ + η″·ż²)).
///
/// Knots: z_k is the cumulative chord length ‖λ_k − λ_{k−1}‖ in posture space, normalised so
/// that z_0 = 0 and z_last = 1. Consecutive duplicate waypoints are refused by validateScene;
/// here they are merged into one knot (so an edited scene never divides by zero), and a path
/// whose waypoints all coincide is the constant posture (η′ = η″ = 0).
///
/// Interpolation:
/// - CubicSpline: the C² natural cubic spline through the knots (η″ = 0 at both ends), each
///   coordinate separately; η′ and η″ are exact derivatives of the cubic pieces.
/// - Linear: straight segments; η′ is constant on each segment and η″ = 0 everywhere it is
///   defined. At an interior corner η′ jumps, i.e. η″ is an impulse there that this class
///   does NOT return: the discrete controller sees it as a jump of q̇_d and the torques as an
///   impulse-like spike at the step that crosses the corner. At a knot, η′ is the derivative
///   of the segment that starts there.
///
/// Outside [0, 1], z is clamped: η(z) is the end posture and η′, η″ those at the end.
/// Evaluation allocates nothing (binary search on the knots, then one cubic); it is called
/// every control step.

#include <vector>

#include <Eigen/Core>

#include "posturelab/core/posture.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// η and its derivatives at one z.
struct PathPoint {
  Posture eta = Posture::Zero();     ///< η(z) [rad]
  Posture deta = Posture::Zero();    ///< η′(z) = dη/dz [rad]
  Posture ddeta = Posture::Zero();   ///< η″(z) = d²η/dz² [rad]
};

/// η(z) through ≥ 1 waypoints (validation asks for ≥ 2).
class PosturePath {
 public:
  /// @param waypoints λ_k [rad], at least one; @param interpolation how they are joined.
  PosturePath(const std::vector<Posture>& waypoints, PathInterpolation interpolation);

  /// η(z) [rad].
  Posture eta(double z) const;
  /// η′(z) [rad per unit z].
  Posture deta(double z) const;
  /// η″(z) [rad per unit z²]; 0 on a linear path.
  Posture ddeta(double z) const;
  /// All three at once (one knot search).
  PathPoint evaluate(double z) const;

  /// z_k of each knot after merging duplicates, z_0 = 0, z_last = 1 (size = knots()).
  const std::vector<double>& knots() const { return knots_; }
  /// The waypoints kept as knots (consecutive duplicates merged) [rad].
  const std::vector<Posture>& knotPostures() const { return points_; }
  PathInterpolation interpolation() const { return interpolation_; }

 private:
  std::size_t segmentOf(double z) const;
  std::vector<double> knots_;
  std::vector<Posture> points_;
  std::vector<Posture> second_;  ///< η″ at each knot (natural spline moments M_k); zero when linear
  PathInterpolation interpolation_;
};

}  // namespace posturelab
