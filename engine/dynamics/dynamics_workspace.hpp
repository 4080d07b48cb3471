// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Preallocated buffers for the planar rigid-body algorithms (RNEA, ABA, CRBA, energy).
///
/// Planar spatial algebra: a motion vector is (ω, vx, vy) [rad/s, m/s, m/s], a force vector
/// is (n, fx, fy) [N·m, N, N], both expressed in the frame of link i: origin at joint i,
/// x along the link. Every per-link quantity is stored as structure-of-arrays, one array of
/// size n per component, so the algorithms are scalar loops without temporaries.

#include <vector>

#include "posturelab/model/arm_model.hpp"

namespace posturelab {

/// Scratch space sized for one ArmModel. Algorithms overwrite it; it holds no state between
/// calls. Use one workspace per thread. Precondition of every algorithm: the workspace was
/// built for a model with the same number of links.
class DynamicsWorkspace {
 public:
  /// Allocates every buffer for model.links() links; no allocation afterwards.
  explicit DynamicsWorkspace(const ArmModel& model);

  /// Number of links the buffers are sized for.
  int links() const { return static_cast<int>(cosQ.size()); }

  // Joint transforms: X_i maps parent-frame motion to link-i frame, rotation by q_i after a
  // shift by L_{i-1} along the parent x axis. Filled by batchSinCos at the start of each call.
  std::vector<double> cosQ, sinQ;        ///< cos q_i, sin q_i [-], size n

  // Link velocity v_i and acceleration a_i (motion vectors, link frame).
  std::vector<double> velW, velX, velY;  ///< v_i = (ω, vx, vy) [rad/s, m/s, m/s]
  std::vector<double> accW, accX, accY;  ///< a_i = (α, ax, ay) [rad/s², m/s², m/s²]

  // Velocity-product acceleration c_i = v_i × S_i q̇_i (ABA), its ω part is zero.
  std::vector<double> biasAccX, biasAccY;  ///< [m/s²]

  // Link force f_i (RNEA) or articulated bias force p_i (ABA) (force vectors, link frame).
  std::vector<double> forceN, forceX, forceY;  ///< (n, fx, fy) [N·m, N, N]

  // Articulated-body (ABA) or composite (CRBA) inertia, symmetric 3×3, upper triangle.
  std::vector<double> inertiaWW, inertiaWX, inertiaWY;  ///< [kg·m², kg·m, kg·m]
  std::vector<double> inertiaXX, inertiaXY, inertiaYY;  ///< [kg, kg, kg]

  // ABA, pass 2 → pass 3: q̈_i = (k0_i − kX_i X − kY_i Y) − (1 + L_{i−1} kY_i) W, with (W, X, Y)
  // the parent's acceleration in its frame (forward_dynamics.cpp states the math).
  std::vector<double> accelerationFree;   ///< k0_i = (u_i − U_xyᵀ c_i) / D_i [rad/s²]
  std::vector<double> accelerationGainX;  ///< kX_i = (R_i U_xy)_x / D_i [1/m]
  std::vector<double> accelerationGainY;  ///< kY_i = (R_i U_xy)_y / D_i [1/m]
};

}  // namespace posturelab
