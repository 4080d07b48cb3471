// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Inverse kinematics of the serpenoid curve (paper, equation 5) and its redundancy,
/// plus a refinement that puts the *discrete* arm's tip exactly on the target.

#include <Eigen/Core>

#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"

namespace posturelab {

class PostureJacobian;

/// First zero of J0: j0,1 ≈ 2.404825557695773 [dimensionless].
inline constexpr double kFirstZeroOfJ0 = 2.4048255576957727686;

/// Restricted inverse of J0 on [0, j0,1]: the A with J0(A) = r, for r ∈ [0, 1].
/// Fails (never NaN) when r is outside [0, 1]. Solved with a Boost.Math root finder.
Result<double> restrictedInverseJ0(double r);

/// Which of the two mirror solutions a1 = ±√(A² − a2²) to take.
enum class IkBranch { Plus, Minus };

/// Closed interval of base inclinations α0 [rad] from which the curve end can reach a target:
/// atan2(y, x) ± J0⁻¹(d/ℓ). This interval is the arm's redundancy.
struct Alpha0Range {
  double lo = 0.0;  ///< smallest reachable α0 [rad]
  double hi = 0.0;  ///< largest reachable α0 [rad]
};

/// Reachable α0 interval for a target (x, y) relative to the base [m], curve length ℓ [m].
/// Fails when the target is beyond the arm (d > ℓ) or the input is not finite.
Result<Alpha0Range> reachableAlpha0(const Eigen::Vector2d& target, double ell);

/// Closed form (5): the posture whose curve end point is `target` (relative to the base) [m]
/// with base inclination `alpha0` [rad]. a2 = wrap(atan2(y, x) − α0) ∈ (−π, π],
/// A = J0⁻¹(d/ℓ), a1 = ±√(A² − a2²). Fails with a message when d > ℓ, when |a2| > A
/// (α0 outside the reachable interval, the message gives the interval), or on non-finite input.
Result<Posture> inverseKinematics(const Eigen::Vector2d& target, double alpha0, double ell,
                                  IkBranch branch = IkBranch::Plus);

/// Outcome of the tip-exact refinement.
struct TipExactSolution {
  Posture posture;             ///< refined (a1, a2, α0); α0 is the one asked for
  Posture closedForm;          ///< the paper's closed form (5) it started from
  double tipError = 0.0;       ///< |discrete tip − target| after refinement [m]
  double postureShift = 0.0;   ///< ‖refined − closed form‖ over (a1, a2) [rad]
  int iterations = 0;          ///< Newton iterations used
};

/// Refines (a1, a2) with α0 held so that the discrete arm's tip (PostureJacobian + forward
/// kinematics, base at the origin) hits `target` [m] to 1e-12 of the arm length.
/// Starts from the closed form (5); fails when that fails or Newton does not converge.
Result<TipExactSolution> inverseKinematicsTipExact(const PostureJacobian& map,
                                                   const Eigen::Vector2d& target, double alpha0,
                                                   IkBranch branch = IkBranch::Plus);

}  // namespace posturelab
