// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A time scaling given on a grid of the path parameter, as the time-optimal retimer
/// (engine/control/time_optimal_scaling.hpp) produces it: at grid points s_0 = 0 < … < s_N = 1
/// the speeds ṡ_k ≥ 0, and between s_k and s_{k+1} the constant acceleration
///   u_k = (ṡ_{k+1}² − ṡ_k²) / (2·(s_{k+1} − s_k)),
/// so that on [t_k, t_{k+1}], with τ = t − t_k:
///   s = s_k + ṡ_k·τ + u_k·τ²/2,  ṡ = ṡ_k + u_k·τ,  s̈ = u_k,
///   t_{k+1} − t_k = 2·(s_{k+1} − s_k) / (ṡ_k + ṡ_{k+1}).
/// This is exact for x = ṡ² linear in s on each interval (TOPP-RA's discretisation).

#include <vector>

#include "posturelab/control/time_point.hpp"

namespace posturelab {

/// z(t) of a grid of (s_k, ṡ_k), piecewise constant acceleration in between.
class TabulatedTiming {
 public:
  /// @param s grid s_0 = 0 < … < s_N = 1 (N ≥ 1); @param sdot ṡ_k ≥ 0 [1/s], same size; every
  /// interval must have ṡ_k + ṡ_{k+1} > 0 (the caller, the retimer, guarantees it).
  TabulatedTiming(std::vector<double> s, std::vector<double> sdot);

  /// z, ż, z̈ at t [s]: at rest at z = 0 before t = 0 and at z = 1 from T on. No allocation
  /// (binary search on the times t_k).
  TimePoint evaluate(double t) const;

  double duration() const { return times_.back(); }  ///< T = t_N [s]
  const std::vector<double>& grid() const { return s_; }        ///< s_k
  const std::vector<double>& speeds() const { return sdot_; }   ///< ṡ_k [1/s]
  const std::vector<double>& times() const { return times_; }   ///< t_k [s], t_0 = 0
  /// u_k [1/s²], size N: the acceleration on [s_k, s_{k+1}].
  const std::vector<double>& accelerations() const { return accel_; }
  /// Largest ṡ_k [1/s].
  double peakSpeed() const;

 private:
  std::vector<double> s_, sdot_, times_, accel_;
};

}  // namespace posturelab
