// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The stability map: ρ of the sampled loop (engine/sim/stability_estimate.hpp) over a grid of
/// uniform gains Kp × Kv at the start of the scene's desired trajectory, per integrator — where
/// the scene's own gains sit against the ρ = 1 edge. The loop is linearized once (gravity,
/// inertia, the controller's model; gain-free) and Φ is composed analytically for each grid
/// point (closedLoopStepMatrix), which at the start (the arm at rest) is the real step's Jacobian.
/// The loop is the rigid plant's at the scene's dt and substeps, with the scene's controller.

#include <functional>
#include <optional>
#include <vector>

#include "posturelab/core/run_control.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/stability_estimate.hpp"

namespace posturelab {

/// One axis of the grid: `count` values from `from` to `to` inclusive, evenly spaced, or
/// evenly in log(value) when `logarithmic`.
struct GainAxis {
  double from = 0.0;
  double to = 0.0;
  int count = 1;  ///< ≥ 1; 1 gives `from` alone
  bool logarithmic = false;
};

/// Largest number of values on one axis.
inline constexpr int kMaxStabilityMapAxis = 1000;

/// The axis' values; fails (naming `name`) on non-finite ends, a count outside [1, kMaxStabilityMapAxis],
/// negative gains, or non-positive ends on a log axis.
Result<std::vector<double>> axisValues(const GainAxis& axis, const std::string& name);

/// The suggestion "largest stable gains for this dt" (largestStableGains on the grid; refined
/// on the ρ = 1 edge by computeStabilityMaps).
struct SuggestedGains {
  double kp = 0.0;   ///< [N·m/rad] (computed torque: [1/s²])
  double kv = 0.0;   ///< [N·m·s/rad] (computed torque: [1/s])
  double rho = 0.0;  ///< ρ at (kp, kv) [-], < 1 − kStabilityTolerance
  /// How far beyond kp the edge may lie: the stable set's largest Kp is in [kp, kp + kpBracket]
  /// [Kp's unit]; 0 when kp is the end of the Kp axis (stable there) or a grid point.
  double kpBracket = 0.0;
  /// The width of the Kv interval the minimum of ρ over Kv was narrowed to [Kv's unit]; 0 on the grid.
  double kvBracket = 0.0;
};

/// ρ over the grid for one integrator.
struct StabilityMap {
  IntegratorType integrator = IntegratorType::Euler;
  std::vector<double> kp;   ///< Kp values, the grid's rows [N·m/rad] (computed torque: [1/s²])
  std::vector<double> kv;   ///< Kv values, the grid's columns [N·m·s/rad] (computed torque: [1/s])
  std::vector<double> rho;  ///< ρ at (kp[i], kv[j]) = rho[i·kv.size() + j] [-]
  double at(std::size_t i, std::size_t j) const { return rho[i * kv.size() + j]; }
  /// The largest stable gains refined off the grid (see computeStabilityMaps); none when no
  /// grid point is stable.
  std::optional<SuggestedGains> suggestion;
};

/// Relative width [-] to which computeStabilityMaps narrows the suggestion's Kp bracket
/// (bisection) and Kv interval (golden section): the suggestion is a property of the scene
/// and the axes' ends to this, not of the grid's resolution.
inline constexpr double kSuggestionRelativeTolerance = 1e-5;

/// The maps of `integrators` over kp × kv at the scene's start, each with its refined
/// suggestion: from the grid's (largestStableGains), Kp is bisected between the largest stable
/// row and the next, each Kp judged stable when the smallest ρ over Kv (the grid's Kv values,
/// then golden section between the best one's neighbours) is < 1 − kStabilityTolerance; the Kv
/// of that smallest ρ at the last stable Kp is the suggestion's. Both to
/// kSuggestionRelativeTolerance. Fails on an invalid scene, an arm beyond
/// kMaxStabilityEstimateLinks, or when cancelled ("cancelled"). `control`: cancel is checked
/// per grid point; progress is (points done, points in all maps) after each grid row, from
/// the calling thread.
Result<std::vector<StabilityMap>> computeStabilityMaps(const Scene& scene, const std::vector<double>& kp,
                                                       const std::vector<double>& kv,
                                                       const std::vector<IntegratorType>& integrators,
                                                       const RunControl& control = {});

/// The grid's "largest stable gains": the stable grid point (ρ < 1 − tolerance) of largest Kp,
/// and of that Kp the Kv of smallest ρ (brackets 0). None when no point is stable.
std::optional<SuggestedGains> largestStableGains(const StabilityMap& map);

}  // namespace posturelab
