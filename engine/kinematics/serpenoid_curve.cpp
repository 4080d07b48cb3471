// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/kinematics/serpenoid_curve.hpp"

#include <cmath>
#include <numbers>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/bessel.hpp>

namespace posturelab {
namespace {

/// Gauss–Kronrod order, depth and relative tolerance of the adaptive quadrature.
constexpr unsigned kKronrodPoints = 31;
constexpr unsigned kMaxDepth = 12;
constexpr double kRelativeTolerance = 1e-12;
/// Depth for each piece of sampleSerpenoid: at most 2^5 intervals of 31 points a piece, so that
/// drawing a curve costs O(count) whatever the posture. (At depth 12 a curve of |a1|, |a2| near
/// the scene bound, 1e3 rad, whose pieces oscillate ~16 times, took 2–3 s of the GUI thread:
/// the monkey's seed 4.) Smooth pieces converge long before.
constexpr unsigned kSampleMaxDepth = 5;

using Quadrature = boost::math::quadrature::gauss_kronrod<double, kKronrodPoints>;

/// ∫_{s0}^{s1} (cos α(s), sin α(s)) ds [m], adaptive to `depth` levels.
Eigen::Vector2d integrateTangent(const Posture& lambda, double ell, double s0, double s1, unsigned depth = kMaxDepth) {
  if (s1 == s0) return Eigen::Vector2d::Zero();
  const auto cosine = [&](double s) { return std::cos(serpenoidInclination(lambda, ell, s)); };
  const auto sine = [&](double s) { return std::sin(serpenoidInclination(lambda, ell, s)); };
  return {Quadrature::integrate(cosine, s0, s1, depth, kRelativeTolerance),
          Quadrature::integrate(sine, s0, s1, depth, kRelativeTolerance)};
}

}  // namespace

double serpenoidCurvature(const Posture& lambda, double ell, double s) {
  // κ(s) = (2π/ℓ)·(a1·cos(2πs/ℓ) + a2·sin(2πs/ℓ))
  const double omega = 2.0 * std::numbers::pi / ell;
  return omega * (lambda[kA1] * std::cos(omega * s) + lambda[kA2] * std::sin(omega * s));
}

double serpenoidInclination(const Posture& lambda, double ell, double s) {
  // α(s) = α0 + a1·sin(2πs/ℓ) − a2·cos(2πs/ℓ) + a2
  const double phase = 2.0 * std::numbers::pi * s / ell;
  return lambda[kAlpha0] + lambda[kA1] * std::sin(phase) + lambda[kA2] * (1.0 - std::cos(phase));
}

Eigen::Vector2d serpenoidEndPoint(const Posture& lambda, double ell) {
  // (x, y)(ℓ) = ℓ·J0(√(a1²+a2²))·(cos(a2+α0), sin(a2+α0))
  const double amplitude = std::hypot(lambda[kA1], lambda[kA2]);
  const double reach = ell * boost::math::cyl_bessel_j(0, amplitude);
  const double heading = lambda[kA2] + lambda[kAlpha0];
  return {reach * std::cos(heading), reach * std::sin(heading)};
}

Eigen::Vector2d serpenoidPointAt(const Posture& lambda, double ell, double s) {
  return integrateTangent(lambda, ell, 0.0, s);
}

std::vector<Eigen::Vector2d> sampleSerpenoid(const Posture& lambda, double ell, int count) {
  if (count < 2) count = 2;
  std::vector<Eigen::Vector2d> points;
  points.reserve(static_cast<std::size_t>(count));
  points.emplace_back(Eigen::Vector2d::Zero());
  // p(s_k) = p(s_{k−1}) + ∫_{s_{k−1}}^{s_k} (cos α, sin α) ds, s_k = k·ℓ/(count−1)
  const double step = ell / static_cast<double>(count - 1);
  for (int k = 1; k < count; ++k) {
    const double s0 = step * static_cast<double>(k - 1);
    const double s1 = (k == count - 1) ? ell : step * static_cast<double>(k);
    points.emplace_back(points.back() + integrateTangent(lambda, ell, s0, s1, kSampleMaxDepth));
  }
  return points;
}

}  // namespace posturelab
