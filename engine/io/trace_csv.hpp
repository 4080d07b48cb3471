// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The trace as CSV (DESIGN.md section 4): the header line of Trace::header(), then one line
/// per row, every value in the shortest decimal form that reads back to the same double
/// (std::to_chars; "0.005", "1e-07", "8"), '\n' line ends.

#include <iosfwd>
#include <string>
#include <variant>

#include "engine/core/result.hpp"
#include "engine/sim/trace.hpp"

namespace posturelab {

/// The whole CSV text of a trace: rows k = 0, every, 2·every, … (every ≥ 1; 1: all rows).
std::string traceToCsv(const Trace& trace, int every = 1);
/// The same text written to `out` block by block (memory: about 1 MB, not the file).
void streamTraceCsv(const Trace& trace, std::ostream& out, int every = 1);
/// Rows traceToCsv(trace, every) writes (header not counted).
int traceCsvRows(const Trace& trace, int every = 1);
/// Writes traceToCsv(trace) to `path` atomically (temporary in the same folder, then rename).
Result<std::monostate> saveTraceCsv(const Trace& trace, const std::string& path);

}  // namespace posturelab
