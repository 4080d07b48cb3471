// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The stability estimate along the run, not only at its start: ρ of the real one-step map
/// (engine/sim/stability_estimate.hpp) at samples t_j = j·T/m, j = 0 … m, of the desired
/// trajectory (q_d, q̇_d, q̈_d at t_j, the controller and feedforward there), and the largest.
/// Each sample freezes the trajectory at t_j: with the arm moving, the velocity and acceleration
/// terms move ρ off its value at rest (the paper's explicit-Euler loop, exactly marginal at
/// rest, reaches ρ ≈ 1 + 5.9e-4 mid-path through the Coriolis terms), so a loop that turns
/// unstable half way is named before the run. A frozen-time ρ > 1 bounds the growth of an
/// error over the N steps of the run by about ρ^N (`growth`); the paper's 1 + 5.9e-4 gives ≈ 2.6.

#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/sim/stability_estimate.hpp"

namespace posturelab {

/// Samples along the path beyond the start: m.
inline constexpr int kPathStabilitySamples = 8;
/// Largest arm sampled along the path (each sample is one 2n × 2n eigenvalue problem).
inline constexpr int kMaxPathStabilityLinks = 40;
/// An unstable path sample warns the user only when ρ^N reaches this growth factor [-].
inline constexpr double kPathGrowthWarning = 10.0;

/// The largest ρ over the samples and where it is.
struct PathStability {
  double spectralRadius = 0.0;  ///< max_j ρ(t_j) [-]
  StabilityLabel label = StabilityLabel::Stable;  ///< classifyStability(spectralRadius)
  double time = 0.0;            ///< t_j of the largest [s]
  double z = 0.0;               ///< z_d(t_j) of the largest [-]
  int samples = 0;              ///< m + 1 points evaluated
  /// ρ^N, N the run's control steps: how much an error could grow over the run [-].
  double growth = 1.0;
};

/// ρ at t_j = j·T/m for j = 0 … m (T the trajectory's duration) with `loop`'s plant,
/// controller, gains, integrator and dt; `steps` N for the growth. Fails as estimateStability
/// does, and for n > kMaxPathStabilityLinks or m < 1. Each thread remembers its last path's
/// samples with what each depends on (StabilityProblemKey): the same path again is answered
/// from them, the same numbers without the eigenvalue problems.
Result<PathStability> estimatePathStability(const StabilityProblem& loop, const DesiredTrajectory& trajectory,
                                            int steps, int samples = kPathStabilitySamples);

}  // namespace posturelab
