// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The trace of a run as CSV (engine/io/trace_csv.hpp: docs/design.md section 4's columns, 17
/// significant digits), written atomically (widgets/atomic_save.hpp): on failure the old file is intact.

#include <variant>
#include <vector>

#include <QString>

#include "posturelab/core/result.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab::gui {

/// "trace-<controller>.csv", the name `posturelab-cli run --out DIR` gives the same run.
QString traceFileName(ControllerType controller);

/// Writes traceToCsv(trace) to `path`. The error names the file and the reason.
Result<std::monostate> exportTraceCsv(const QString& path, const Trace& trace);

/// Writes one file per run into `folder` (made if missing), named by traceFileName. Every file
/// is written in full before any replaces its old version, so a failed write changes none.
/// The value is the paths written, in run order.
Result<std::vector<QString>> exportTraceCsvs(const QString& folder, const std::vector<SimulationRun>& runs);

}  // namespace posturelab::gui
