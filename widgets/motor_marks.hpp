// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What the torque plot marks of the motors, in the torque dock and in `run --plots` alike: the
/// lines at ±limit and ±f·limit, and the intervals of a run where the motors saturated (trace
/// column `saturated` > 0, i.e. at least one joint's applied torque was clamped to its limit).

#include <vector>

#include "posturelab/model/scene.hpp"
#include "posturelab/sim/trace.hpp"

namespace posturelab::widgets {

/// The torque plot's limit lines [N·m]; 0: no line.
struct TorqueLimitLines {
  double limit = 0.0;             ///< the largest joint's arm.torque_limit
  double feedforwardLimit = 0.0;  ///< f·limit for a time-optimal timing (what τ_ff may use)
};

/// The lines of `scene`: none without arm.torque_limit; f·limit only when time-optimal.
TorqueLimitLines torqueLimitLines(const Scene& scene);

/// A stretch of time [s], begin < end.
struct TimeInterval {
  double begin = 0.0;  ///< [s]
  double end = 0.0;    ///< [s]
};

/// The saturated stretches of `trace`: each run of consecutive rows with `saturated` > 0 from
/// its first row's t to the next row's t (the last row's t at the end of the trace), so a single
/// saturated control step still has its width. None without the column. Any thread; O(rows).
std::vector<TimeInterval> saturatedIntervals(const Trace& trace);

}  // namespace posturelab::widgets
