// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The clock the background jobs measure their progress delay on
/// (DebouncedJob::kProgressDelayMilliseconds): std::chrono::steady_clock, or one a test sets,
/// which only moves when the test's jobs advance it, so that what a test sees does not depend
/// on the machine's speed.

#include <chrono>
#include <functional>
#include <utility>

namespace posturelab::gui {

/// A clock; called on the worker threads, so it must be thread-safe.
using JobClock = std::function<std::chrono::steady_clock::time_point()>;

namespace detail {
inline JobClock& jobClockSlot() {
  static JobClock clock;
  return clock;
}
}  // namespace detail

/// Makes the jobs started from now on measure on `clock`; an empty clock: steady_clock again.
/// Call on the GUI thread.
inline void setJobClock(JobClock clock) { detail::jobClockSlot() = std::move(clock); }

/// The clock a job started now measures on.
inline JobClock jobClock() {
  if (const JobClock& clock = detail::jobClockSlot()) return clock;
  return [] { return std::chrono::steady_clock::now(); };
}

}  // namespace posturelab::gui
