// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The trace as CSV (docs/design.md section 4): the header line of Trace::header(), then one line
/// per row, every value in the shortest decimal form that reads back to the same double
/// (std::to_chars; "0.005", "1e-07", "8"), '\n' line ends.

#include <iosfwd>
#include <string>
#include <variant>

#include "posturelab/core/result.hpp"
#include "posturelab/sim/trace.hpp"

namespace posturelab {

/// The whole CSV text of a trace: rows k = 0, every, 2·every, … (every ≥ 1; 1: all rows).
std::string traceToCsv(const Trace& trace, int every = 1);
/// The same text written to `out` block by block (memory: about 1 MB, not the file).
void streamTraceCsv(const Trace& trace, std::ostream& out, int every = 1);
/// Rows traceToCsv(trace, every) writes (header not counted).
int traceCsvRows(const Trace& trace, int every = 1);
/// Writes traceToCsv(trace) to `path` atomically (temporary in the same folder, then rename).
Result<std::monostate> saveTraceCsv(const Trace& trace, const std::string& path);

/// The same CSV written as a streamed run makes its rows (SimulationOptions::traceSink): the
/// header with the first block, then rows k = 0, every, 2·every, … of the run (k counted over
/// the whole run, not the block). The bytes are streamTraceCsv's of the whole trace (the header
/// even when no row comes); memory: one block of text (about 1 MB), not the file.
class TraceCsvWriter final : public TraceSink {
 public:
  /// @param out the file's stream (not owned; it must outlive the writer); @param links the
  /// arm's n (the header's columns); @param every ≥ 1.
  /// @param saturationColumn the scene has arm.torque_limit (the trace's `saturated` column).
  TraceCsvWriter(std::ostream& out, int links, int every = 1, bool saturationColumn = false);
  ~TraceCsvWriter() override;
  TraceCsvWriter(const TraceCsvWriter&) = delete;
  TraceCsvWriter& operator=(const TraceCsvWriter&) = delete;

  void write(const Trace& block, int firstRow) override;
  /// Writes out what is buffered (also done by the destructor). The stream's state tells
  /// whether the writes succeeded.
  void flush();
  /// Rows written so far (header not counted).
  int rows() const { return rows_; }

 private:
  std::ostream& out_;
  int every_;
  int rows_ = 0;
  std::string block_;
};

}  // namespace posturelab
