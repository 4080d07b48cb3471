// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The continuous serpenoid curve of length ℓ (paper, equations 1–4).
/// Arc length s ∈ [0, ℓ] is measured from the base; the base sits at the origin here
/// (callers add the arm's base position).

#include <vector>

#include <Eigen/Core>

#include "posturelab/core/posture.hpp"

namespace posturelab {

/// Curvature (1): κ(s) = (2π/ℓ)·a1·cos(2πs/ℓ) + (2π/ℓ)·a2·sin(2πs/ℓ)  [1/m].
/// @param lambda posture (a1, a2, α0); @param ell curve length ℓ [m] > 0; @param s arc length [m].
double serpenoidCurvature(const Posture& lambda, double ell, double s);

/// Inclination (2): α(s) = α0 + a1·sin(2πs/ℓ) − a2·cos(2πs/ℓ) + a2  [rad].
double serpenoidInclination(const Posture& lambda, double ell, double s);

/// Exact end point (3)(4): ℓ·J0(√(a1²+a2²))·(cos(a2+α0), sin(a2+α0))  [m], J0 from Boost.Math.
Eigen::Vector2d serpenoidEndPoint(const Posture& lambda, double ell);

/// Point of the curve at arc length s [m], by adaptive quadrature of (cos α, sin α) [m].
Eigen::Vector2d serpenoidPointAt(const Posture& lambda, double ell, double s);

/// `count` ≥ 2 points evenly spaced in s from the base (s = 0) to the end (s = ℓ) [m],
/// integrated piecewise with a bounded depth a piece, so the cost is O(count) for any posture;
/// for drawing the curve.
std::vector<Eigen::Vector2d> sampleSerpenoid(const Posture& lambda, double ell, int count);

}  // namespace posturelab
