// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Sines and cosines of many angles at once, for the joint transforms of the dynamics.

namespace posturelab {

/// sine[i] = sin(angle[i]), cosine[i] = cos(angle[i]) for i < count; angles in rad.
/// On x86-64 this calls glibc's vector math library (libmvec, 4 lanes with AVX2 and FMA,
/// else 2 lanes), accurate to a few ulp; elsewhere std::sin and std::cos.
void batchSinCos(const double* angle, int count, double* sine, double* cosine);

}  // namespace posturelab
