// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The posture space: λ = (a1, a2, α0) fixes the whole serpenoid curve (paper, section 3).

#include <Eigen/Core>

namespace posturelab {

/// A posture λ = (a1, a2, α0) [rad, rad, rad]: a1, a2 the curvature coefficients of (1),
/// α0 the inclination of the curve at the base. (0, 0, 0) is the straight reference posture on x.
using Posture = Eigen::Vector3d;

/// Index of each coordinate inside a Posture.
enum PostureIndex : int { kA1 = 0, kA2 = 1, kAlpha0 = 2 };

}  // namespace posturelab
