// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// RunControl: how the caller of long work stops it and hears how far it got. Every long
/// engine computation takes one — simulate, runScene, sweeps, obstacle-map slices, the posture
/// planner, the tip-path tracker, stability maps and estimates, collision replay — so that a
/// GUI runner, the command line's Ctrl+C and Python's interrupt check all reach it one way.
///
/// Progress is (done, total) in the computation's own unit (control steps, runs, rows, grid
/// points: each options struct says which, and from which thread it is called). Work without
/// a natural count reports a fraction f ∈ [0, 1] as (round(f·kFractionUnits), kFractionUnits).

#include <atomic>
#include <cmath>
#include <functional>

namespace posturelab {

struct RunControl {
  /// The denominator of reportFraction: a fraction is reported in millionths.
  static constexpr long long kFractionUnits = 1'000'000;

  /// Set to true by the caller (from any thread) to stop early. Not owned; may be null.
  const std::atomic<bool>* cancel = nullptr;
  /// Called with (units done, units total); `done` never decreases within one computation.
  /// Which thread calls it is stated by the computation taking the RunControl.
  std::function<void(long long done, long long total)> progress;

  /// True once the caller has asked to stop (a relaxed read: it only has to be seen soon).
  [[nodiscard]] bool cancelled() const noexcept {
    return cancel != nullptr && cancel->load(std::memory_order_relaxed);
  }

  /// Tells the caller (done, total), when it listens.
  void report(long long done, long long total) const {
    if (progress) progress(done, total);
  }

  /// Tells the caller the fraction f ∈ [0, 1] done (clamped), as millionths.
  void reportFraction(double fraction) const {
    if (!progress) return;
    const double clamped = std::isfinite(fraction) ? std::fmin(std::fmax(fraction, 0.0), 1.0) : 0.0;
    progress(std::llround(clamped * static_cast<double>(kFractionUnits)), kFractionUnits);
  }
};

}  // namespace posturelab
