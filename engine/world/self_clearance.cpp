// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/world/self_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace posturelab {
namespace {

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Distance from p to the segment a–b: |p − (a + t·(b − a))| with t = clamp((p−a)·(b−a)/|b−a|², 0, 1).
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// The segments cross (proper or touching) when each one's end points are not strictly on one
/// side of the other's line.
bool segmentsCross(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1) {
  const double d1 = cross(a1 - a0, b0 - a0);
  const double d2 = cross(a1 - a0, b1 - a0);
  const double d3 = cross(b1 - b0, a0 - b0);
  const double d4 = cross(b1 - b0, a1 - b0);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

}  // namespace

double segmentDistance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                       const Eigen::Vector2d& b1) {
  if (segmentsCross(a0, a1, b0, b1)) return 0.0;
  // Apart (or touching at an end): the nearest pair has an end point of one segment.
  return std::min({pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                   pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)});
}

double selfClearance(const Eigen::Ref<const Eigen::Matrix2Xd>& joints, double radius,
                     const std::atomic<bool>* cancel) {
  const Eigen::Index n = joints.cols() - 1;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i + 2 < n; ++i) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return std::numeric_limits<double>::quiet_NaN();
    const Eigen::Vector2d a0 = joints.col(i), a1 = joints.col(i + 1);
    const Eigen::Vector2d midA = 0.5 * (a0 + a1);
    const double halfA = 0.5 * (a1 - a0).norm();
    for (Eigen::Index j = i + 2; j < n; ++j) {
      const Eigen::Vector2d b0 = joints.col(j), b1 = joints.col(j + 1);
      // |mid_a − mid_b| − (|a|+|b|)/2 bounds the segment distance from below.
      const double lower = (midA - 0.5 * (b0 + b1)).norm() - halfA - 0.5 * (b1 - b0).norm() - 2.0 * radius;
      if (lower >= best) continue;
      best = std::min(best, segmentDistance(a0, a1, b0, b1) - 2.0 * radius);
    }
  }
  return std::isinf(best) ? best : std::max(0.0, best);
}

}  // namespace posturelab
