// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The plane's small formulas that several parts need (kinematics, the tip tracker, the tools
/// and views of the workbench): written once, here.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace posturelab {

/// `angle` [rad] wrapped into (−π, π]: angle − 2πk for the integer k that puts it there.
inline double wrapAngle(double angle) {
  constexpr double kPi = std::numbers::pi;
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

/// Distance [m] from the point p to the segment a–b: |p − (a + t·(b − a))| with
/// t = clamp((p − a)·(b − a) / |b − a|², 0, 1) (t = 0 for a segment of zero length).
inline double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace posturelab
