// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/tabulated_timing.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace posturelab {

TabulatedTiming::TabulatedTiming(std::vector<double> s, std::vector<double> sdot)
    : s_(std::move(s)), sdot_(std::move(sdot)) {
  assert(s_.size() >= 2 && s_.size() == sdot_.size());
  const std::size_t intervals = s_.size() - 1;
  times_.assign(s_.size(), 0.0);
  accel_.assign(intervals, 0.0);
  for (std::size_t k = 0; k < intervals; ++k) {
    const double ds = s_[k + 1] - s_[k];
    // Δt = 2Δs / (ṡ_k + ṡ_{k+1}), u = (ṡ_{k+1}² − ṡ_k²) / (2Δs).
    times_[k + 1] = times_[k] + 2.0 * ds / (sdot_[k] + sdot_[k + 1]);
    accel_[k] = (sdot_[k + 1] * sdot_[k + 1] - sdot_[k] * sdot_[k]) / (2.0 * ds);
  }
}

TimePoint TabulatedTiming::evaluate(double t) const {
  TimePoint point;
  if (!(t >= 0.0)) return point;  // before the start (or NaN): at rest at z = 0
  if (t >= times_.back()) {
    point.z = 1.0;
    return point;
  }
  // The interval k with t_k ≤ t < t_{k+1}.
  const auto next = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (next - times_.begin()) - 1));
  const double tau = t - times_[k];
  const double u = accel_[k];
  point.z = std::min(s_[k + 1], s_[k] + sdot_[k] * tau + 0.5 * u * tau * tau);
  point.zdot = std::max(0.0, sdot_[k] + u * tau);
  point.zddot = u;
  return point;
}

double TabulatedTiming::peakSpeed() const { return *std::max_element(sdot_.begin(), sdot_.end()); }

}  // namespace posturelab
