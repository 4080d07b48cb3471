// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The trace as CSV (DESIGN.md section 4): the header line of Trace::header(), then one line
/// per row, every value with 17 significant digits (round-trip exact), '\n' line ends.

#include <iosfwd>
#include <string>
#include <variant>

#include "engine/core/result.hpp"
#include "engine/sim/trace.hpp"

namespace posturelab {

/// The whole CSV text of a trace.
std::string traceToCsv(const Trace& trace);
/// The same text written to `out` row by row (memory: one row, not the file).
void writeTraceCsv(const Trace& trace, std::ostream& out);
/// Writes traceToCsv(trace) to `path` atomically (temporary in the same folder, then rename).
Result<std::monostate> saveTraceCsv(const Trace& trace, const std::string& path);

}  // namespace posturelab
