// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Sines and cosines of many angles at once, for the joint transforms of the dynamics.

namespace posturelab {

/// sine[i] = sin(angle[i]), cosine[i] = cos(angle[i]) for i < count; angles in rad.
/// On x86-64 this calls glibc's vector math library (libmvec, 4 lanes with AVX2 and FMA,
/// else 2 lanes), accurate to a few ulp; elsewhere std::sin and std::cos.
void batchSinCos(const double* angle, int count, double* sine, double* cosine);

/// The same for the running sum θ_k = start + step_0 + … + step_k (added in that order),
/// i < count: sine[k] = sin θ_k, cosine[k] = cos θ_k, bit for bit what batchSinCos gives for
/// those θ_k. Returns θ_{count−1} (start when count is 0). For the link directions of a
/// planar arm (engine/kinematics/link_directions.hpp): θ_k is link k's absolute angle [rad].
double batchSinCosOfRunningSum(const double* step, int count, double start, double* sine, double* cosine);

}  // namespace posturelab
