// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A simulation over the memory budget (or one the machine ran out of memory for) is said in a
/// dialog, not only on the status bar, in the workbench's own terms: what the run needs and
/// what a run may use, which Properties fields make it smaller (Step dt, Duration T, Links n),
/// and a button that sets the smallest larger dt at which it fits.

#include <cstdint>
#include <functional>
#include <optional>

class QWidget;

namespace posturelab {
struct Scene;
}

namespace posturelab::gui {

struct SimulationResult;

/// The smallest dt of the 1-2-5 series (…, 0.001, 0.002, 0.005, 0.01, …) above `scene`'s dt at
/// which one run of the scene fits `limit` bytes [s]; none when not even dt = T fits.
std::optional<double> fittingTimeStep(const Scene& scene, std::uint64_t limit);

/// Opens (non-blocking, deleted on close) the "Not simulated" warning for `result`, whose
/// memoryError is set, against the budget `limit` [bytes]; object name "memoryErrorBox". Its
/// "Use dt = … s" button (object name "useFittingTimeStep"; shown when fittingTimeStep has one)
/// calls `useTimeStep` with that dt.
void showMemoryErrorDialog(QWidget* parent, const SimulationResult& result, std::uint64_t limit,
                           const std::function<void(double dt)>& useTimeStep);

}  // namespace posturelab::gui
