// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// How close the arm comes to itself: the smallest surface-to-surface gap between the capsules
/// of two non-adjacent links (|i − j| ≥ 2; adjacent links share a joint and always touch).
/// Computed in double precision from the joint positions; World (Box2D, float) only answers
/// whether two links touch, a tip-path tracker needs how much room is left.

#include <atomic>

#include <Eigen/Core>

namespace posturelab {

/// min over link pairs i < j − 1 of dist(segment i, segment j) − r_i − r_j [m], 0 when two
/// capsules touch or overlap, +∞ for arms of fewer than 3 links.
/// @param joints joint positions [m], 2×(n+1) (column i is the start of link i, column n the tip);
/// @param radius capsule radius of every link [m] ≥ 0 (half the link width);
/// @param cancel when set (read before each link's row of pairs): stop and return NaN. The
/// pairs are O(n²), 5·10⁹ for 100000 links: tens of seconds a window closing would wait for.
double selfClearance(const Eigen::Ref<const Eigen::Matrix2Xd>& joints, double radius,
                     const std::atomic<bool>* cancel = nullptr);

/// Distance [m] between the plane segments a0–a1 and b0–b1 (0 when they cross).
double segmentDistance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                       const Eigen::Vector2d& b1);

}  // namespace posturelab
