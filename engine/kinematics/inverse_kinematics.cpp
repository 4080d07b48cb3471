// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/plane_math.hpp"
#include "posturelab/core/number_text.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include <Eigen/LU>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"

namespace posturelab {
namespace {

constexpr double kPi = std::numbers::pi;
/// Digits of the numbers in this file's messages: enough to tell a target just beyond reach
/// from the arm's length, and an α0 just outside its interval from the interval's end.
constexpr int kReachDigits = 10;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
/// A target at d ≤ ℓ·(1 + kReachSlack) counts as reachable (rounding of ℓ·(cos φ, sin φ)).
constexpr double kReachSlack = 8.0 * kEpsilon;
/// |a2| may exceed A by this much [rad] before α0 counts as outside the interval (rounding).
constexpr double kInclinationSlack = 16.0 * kEpsilon;
/// Tip-exact refinement: converged when |tip − target| ≤ kTipTolerance·ℓ.
constexpr double kTipTolerance = 1e-12;
constexpr int kMaxNewtonIterations = 60;
constexpr int kMaxStepHalvings = 40;
/// |det J| ≤ kSingularJacobian·‖J‖_F² counts as a rank-deficient tip Jacobian.
constexpr double kSingularJacobian = 1e-12;

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// J0⁻¹(d/ℓ) for a validated target, or a failure when it lies beyond the arm.
Result<double> amplitudeForTarget(const Eigen::Vector2d& target, double ell) {
  if (!finite(target)) return fail("target (" + formatNumber(target.x(), kReachDigits) + ", " +
                                   formatNumber(target.y(), kReachDigits) + ") is not finite");
  if (!std::isfinite(ell) || ell <= 0.0)
    return fail("arm length must be positive and finite (got " + formatNumber(ell, kReachDigits) + " m)");
  const double distance = target.norm();
  if (distance > ell * (1.0 + kReachSlack))
    return fail(FailureKind::Infeasible, "target is beyond the arm: distance " + formatNumber(distance, kReachDigits) +
                " m from the base, arm length " + formatNumber(ell, kReachDigits) + " m");
  return restrictedInverseJ0(std::min(distance / ell, 1.0));
}

/// ∂tip/∂(a1, a2) = tipJacobian(q)·Jλ[:, 0:2] [m/rad], in O(n): with θ_k the absolute link
/// angles, ∂tip/∂q_j = Σ_{k≥j} L_k·(−sin θ_k, cos θ_k) (suffix sums from the tip).
Eigen::Matrix2d tipPostureJacobian(const PostureJacobian& map, const Eigen::VectorXd& q) {
  const Eigen::VectorXd& lengths = map.linkLengths();
  const Eigen::MatrixX3d& jacobian = map.jacobian();
  const Eigen::Index n = q.size();
  double theta = q.sum();
  Eigen::Vector2d suffix = Eigen::Vector2d::Zero();
  Eigen::Matrix2d result = Eigen::Matrix2d::Zero();
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    suffix += lengths[j] * Eigen::Vector2d(-std::sin(theta), std::cos(theta));
    result.col(0) += suffix * jacobian(j, kA1);
    result.col(1) += suffix * jacobian(j, kA2);
    theta -= q[j];
  }
  return result;
}

/// δ with J·δ = −F: Newton's step when J is well conditioned; when J is (nearly) rank 1,
/// J⁺ = Jᵀ/‖J‖_F², the Moore–Penrose inverse of a rank-1 matrix (least squares, minimum norm).
Eigen::Vector2d leastSquaresStep(const Eigen::Matrix2d& jacobian, const Eigen::Vector2d& error) {
  const double scale = jacobian.squaredNorm();
  if (!(scale > 0.0)) return Eigen::Vector2d::Zero();
  const double determinant = jacobian.determinant();
  if (std::abs(determinant) > kSingularJacobian * scale) return -(jacobian.inverse() * error);
  return -(jacobian.transpose() * error) / scale;
}

}  // namespace

Result<double> restrictedInverseJ0(double r) {
  if (!std::isfinite(r) || r < 0.0 || r > 1.0)
    return fail("J0 inverse: argument must be in [0, 1] (got " + formatNumber(r, kReachDigits) + ")");
  if (r == 1.0) return 0.0;
  if (r == 0.0) return kFirstZeroOfJ0;
  // Solve J0(A) = r on [0, j0,1], where J0 falls monotonically from 1 to 0.
  const auto residual = [r](double a) { return boost::math::cyl_bessel_j(0, a) - r; };
  const double atZero = residual(kFirstZeroOfJ0);
  if (atZero >= 0.0) return kFirstZeroOfJ0;  // r below J0 of the rounded zero
  std::uintmax_t iterations = 200;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      residual, 0.0, kFirstZeroOfJ0, 1.0 - r, atZero,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 1),
      iterations);
  double a = 0.5 * (lo + hi);
  // One Newton step with J0′ = −J1 polishes the bracket's midpoint where the slope allows.
  const double slope = -boost::math::cyl_bessel_j(1, a);
  if (slope < -std::sqrt(kEpsilon)) {
    const double polished = a - residual(a) / slope;
    if (polished >= lo && polished <= hi) a = polished;
  }
  return a;
}

Result<Alpha0Range> reachableAlpha0(const Eigen::Vector2d& target, double ell) {
  const auto amplitude = amplitudeForTarget(target, ell);
  if (!amplitude) return amplitude.failure();
  // At the base (d = 0) every direction of the end point is the same point: all α0 reach it.
  if (target.x() == 0.0 && target.y() == 0.0) return Alpha0Range{-kPi, kPi};
  const double direction = std::atan2(target.y(), target.x());
  return Alpha0Range{direction - *amplitude, direction + *amplitude};
}

Result<Posture> inverseKinematics(const Eigen::Vector2d& target, double alpha0, double ell,
                                  IkBranch branch) {
  if (!std::isfinite(alpha0)) return fail("alpha0 is not finite (got " + formatNumber(alpha0, kReachDigits) + ")");
  const auto amplitude = amplitudeForTarget(target, ell);
  if (!amplitude) return amplitude.failure();
  const double a = *amplitude;
  const double sign = branch == IkBranch::Plus ? 1.0 : -1.0;
  // At the base J0(A) = 0 fixes A = j0,1 and leaves the direction free: take a2 = 0.
  if (target.x() == 0.0 && target.y() == 0.0) return Posture(sign * a, 0.0, alpha0);
  // a2 = wrap(atan2(y, x) − α0), a1 = ±√(A² − a2²)
  double a2 = wrapAngle(std::atan2(target.y(), target.x()) - alpha0);
  if (std::abs(a2) > a + kInclinationSlack) {
    const double direction = std::atan2(target.y(), target.x());
    return fail(FailureKind::Infeasible, "alpha0 " + formatNumber(alpha0, kReachDigits) + " rad is outside the reachable interval [" +
                formatNumber(direction - a, kReachDigits) + ", " + formatNumber(direction + a, kReachDigits) +
                "] rad (mod 2π) for target (" + formatNumber(target.x(), kReachDigits) + ", " +
                formatNumber(target.y(), kReachDigits) + ") m");
  }
  a2 = std::clamp(a2, -a, a);
  const double a1 = sign * std::sqrt(std::max(0.0, (a - a2) * (a + a2)));
  return Posture(a1, a2, alpha0);
}

Result<TipExactSolution> inverseKinematicsTipExact(const PostureJacobian& map,
                                                   const Eigen::Vector2d& target, double alpha0,
                                                   IkBranch branch) {
  const double ell = map.curveLength();
  const auto closedForm = inverseKinematics(target, alpha0, ell, branch);
  if (!closedForm) return closedForm.failure();

  TipExactSolution solution;
  solution.closedForm = *closedForm;
  solution.posture = *closedForm;
  const double tolerance = kTipTolerance * ell;
  Eigen::VectorXd q(map.links());
  const Eigen::VectorXd& lengths = map.linkLengths();
  const auto tipError = [&](const Posture& lambda) {
    map.jointAngles(lambda, q);
    return Eigen::Vector2d(tipPosition(lengths, q) - target);
  };

  // Newton on F(a1, a2) = tip(Jλ·λ) − target with α0 held; the step solves
  // (∂tip/∂(a1, a2))·δ = −F in least squares, halved until |F| decreases.
  Eigen::Vector2d error = tipError(solution.posture);
  double errorNorm = error.norm();
  int iteration = 0;
  while (errorNorm > tolerance && iteration < kMaxNewtonIterations) {
    ++iteration;
    const Eigen::Matrix2d jacobian = tipPostureJacobian(map, q);
    const Eigen::Vector2d step = leastSquaresStep(jacobian, error);
    if (!finite(step)) break;
    double scale = 1.0;
    bool improved = false;
    for (int halving = 0; halving <= kMaxStepHalvings; ++halving, scale *= 0.5) {
      Posture trial = solution.posture;
      trial.head<2>() += scale * step;
      const Eigen::Vector2d trialError = tipError(trial);
      if (trialError.norm() < errorNorm) {
        solution.posture = trial;
        error = trialError;
        errorNorm = trialError.norm();
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  if (!(errorNorm <= tolerance))
    return fail(FailureKind::Infeasible, "tip-exact refinement did not converge for the " + std::to_string(map.links()) +
                "-link arm: the tip stays " + formatNumber(errorNorm, kReachDigits) + " m from target (" +
                formatNumber(target.x(), kReachDigits) + ", " + formatNumber(target.y(), kReachDigits) + ") with alpha0 " +
                formatNumber(alpha0, kReachDigits) + " rad after " + std::to_string(iteration) +
                " Newton iterations (tolerance " + formatNumber(tolerance, kReachDigits) + " m)");
  solution.tipError = errorNorm;
  solution.iterations = iteration;
  solution.postureShift = (solution.posture - solution.closedForm).head<2>().norm();
  return solution;
}

}  // namespace posturelab
