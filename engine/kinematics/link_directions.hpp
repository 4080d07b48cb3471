// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The absolute direction of every link, θ_i = q_1 + … + q_i, as (cos θ_i, sin θ_i): the one
/// trigonometry that forward kinematics, the tip and the per-row arm pose all share, so that
/// they agree bit for bit. The angles are summed from the base and their sines and cosines
/// taken a block at a time by batchSinCosOfRunningSum (vector math, a few ulp), not one
/// std::sin and std::cos per link.

#include <algorithm>

#include <Eigen/Core>

#include "posturelab/core/batch_sin_cos.hpp"

namespace posturelab {

/// Links per batchSinCosOfRunningSum call: the stack buffers' size (no allocation at any n).
inline constexpr int kLinkDirectionBlock = 32;

/// Calls visit(i, cos θ_i, sin θ_i) for i = 0 … n−1 in order, θ_i = Σ_{j ≤ i} q_j [rad]
/// (summed in that order).
template <class Visit>
void forEachLinkDirection(const Eigen::Ref<const Eigen::VectorXd>& q, Visit&& visit) {
  const int n = static_cast<int>(q.size());
  double sine[kLinkDirectionBlock], cosine[kLinkDirectionBlock];
  double sum = 0.0;
  for (int first = 0; first < n; first += kLinkDirectionBlock) {
    const int count = std::min(kLinkDirectionBlock, n - first);
    sum = batchSinCosOfRunningSum(q.data() + first, count, sum, sine, cosine);
    for (int k = 0; k < count; ++k) visit(first + k, cosine[k], sine[k]);
  }
}

}  // namespace posturelab
