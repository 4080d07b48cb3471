// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A simulation over the memory budget (or one the machine ran out of memory for) is said in a
/// dialog, not only on the status bar: the engine's estimate as the informative text.

class QWidget;

namespace posturelab::gui {

struct SimulationResult;

/// Opens (non-blocking, deleted on close) the "Not simulated" warning for `result`, whose
/// memoryError is set; object name "memoryErrorBox".
void showMemoryErrorDialog(QWidget* parent, const SimulationResult& result);

}  // namespace posturelab::gui
