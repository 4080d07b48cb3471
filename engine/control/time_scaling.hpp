// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The time scaling z(t): how fast the path parameter goes from 0 to 1 over the duration T
/// (paper section 5; z̈ enters the feedforward torque τ_ff = μ(z)·z̈ + ν(z, ż)).
/// For t < 0: z = ż = z̈ = 0; for t ≥ T: z = 1, ż = z̈ = 0. Allocation-free.
///
/// Profiles (τ = t/T):
/// - BangBang, the paper's: z̈ = +4/T² on [0, T/2), −4/T² on [T/2, T); z = 2τ² then
///   1 − 2(1 − τ)²; peak speed ż(T/2) = 2/T; z̈ jumps at 0, T/2 and T.
/// - Trapezoidal: constant z̈ = a on [0, fT), cruise at ż = v on [fT, (1 − f)T), z̈ = −a on
///   [(1 − f)T, T), with f the accel fraction in (0, 0.5] (default 1/4), v = 1/((1 − f)T),
///   a = v/(fT). f = 0.5 is the bang-bang profile.
/// - Quintic: z = 10τ³ − 15τ⁴ + 6τ⁵; ż = z̈ = 0 at both ends, z̈ continuous; peak speed 15/(8T).
/// - TimeOptimal: a TabulatedTiming that the retimer computed (engine/control/
///   time_optimal_scaling.hpp); T is its duration.

#include <memory>

#include "posturelab/control/tabulated_timing.hpp"
#include "posturelab/control/time_point.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// z(t) for one profile and duration.
class TimeScaling {
 public:
  /// Default fraction of T spent accelerating in the trapezoidal profile.
  static constexpr double kDefaultAccelFraction = 0.25;

  /// @param profile the shape of z(t);
  /// @param duration T [s] > 0 (a non-positive or non-finite T is treated as a jump at t = 0:
  /// z = 1 for t ≥ 0, callers validate first); @param accelFraction trapezoidal only, clamped
  /// into (0, 0.5].
  TimeScaling(TimingProfile profile, double duration,
              double accelFraction = kDefaultAccelFraction);
  /// The time-optimal profile: z(t) of a computed table (shared, immutable; copies are cheap).
  explicit TimeScaling(std::shared_ptr<const TabulatedTiming> table);

  double z(double t) const { return evaluate(t).z; }
  double zdot(double t) const { return evaluate(t).zdot; }
  double zddot(double t) const { return evaluate(t).zddot; }
  /// z, ż, z̈ at time t [s].
  TimePoint evaluate(double t) const;

  TimingProfile profile() const { return profile_; }
  double duration() const { return duration_; }      ///< T [s]
  double accelFraction() const { return fraction_; } ///< f (trapezoidal)
  /// Largest ż over [0, T] [1/s]: 2/T, 1/((1 − f)T), 15/(8T) or the table's largest ṡ_k.
  double peakSpeed() const;
  /// The table of the time-optimal profile; null for the closed-form profiles.
  const TabulatedTiming* table() const { return table_.get(); }

 private:
  TimingProfile profile_;
  double duration_;
  double fraction_;
  std::shared_ptr<const TabulatedTiming> table_;
};

}  // namespace posturelab
