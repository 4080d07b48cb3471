// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/trace_csv.hpp"

#include <ostream>
#include <charconv>

#include "posturelab/core/atomic_file.hpp"

namespace posturelab {

namespace {

/// The header line of `trace`, '\n'-terminated, appended to `line`.
void appendHeader(const Trace& trace, std::string& line) {
  const auto names = trace.header();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c > 0) line += ',';
    line += names[c];
  }
  line += '\n';
}

/// Row k of `trace` as one '\n'-terminated line, appended to `line`.
void appendRow(const Trace& trace, int k, std::string& line) {
  char buffer[64];
  const double* row = trace.row(k);
  for (int c = 0; c < trace.columns(); ++c) {
    if (c > 0) line += ',';
    // Shortest decimal that reads back to the same double (round-trip exact).
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, row[c]);
    line.append(buffer, written.ptr);
  }
  line += '\n';
}

/// Calls `sink(line)` for the header and every written row, in file order.
template <class Sink>
void writeTraceCsv(const Trace& trace, int every, Sink&& sink) {
  std::string line;
  appendHeader(trace, line);
  sink(line);
  const int stride = every < 1 ? 1 : every;
  for (int k = 0; k < trace.rows(); k += stride) {
    line.clear();
    appendRow(trace, k, line);
    sink(line);
  }
}

/// Text is handed to the stream in blocks of about this many bytes.
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

}  // namespace

std::string traceToCsv(const Trace& trace, int every) {
  std::string text;
  // About 20 characters a value; the string grows if that is short.
  text.reserve(static_cast<std::size_t>(traceCsvRows(trace, every) + 1) *
               static_cast<std::size_t>(trace.columns()) * 20);
  writeTraceCsv(trace, every, [&](const std::string& line) { text += line; });
  return text;
}

void streamTraceCsv(const Trace& trace, std::ostream& out, int every) {
  // Written in blocks of about 1 MB: few stream calls, memory of one block, not of the file.
  std::string block;
  writeTraceCsv(trace, every, [&](const std::string& line) {
    block += line;
    if (block.size() >= kBlockBytes) {
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
      block.clear();
    }
  });
  out.write(block.data(), static_cast<std::streamsize>(block.size()));
}

int traceCsvRows(const Trace& trace, int every) {
  const int stride = every < 1 ? 1 : every;
  return trace.rows() == 0 ? 0 : (trace.rows() - 1) / stride + 1;
}

Result<std::monostate> saveTraceCsv(const Trace& trace, const std::string& path) {
  return writeFileAtomically(path, traceToCsv(trace));
}

TraceCsvWriter::TraceCsvWriter(std::ostream& out, int links, int every, bool saturationColumn)
    : out_(out), every_(every < 1 ? 1 : every) {
  appendHeader(Trace(links, 0, saturationColumn), block_);
}

TraceCsvWriter::~TraceCsvWriter() { flush(); }

void TraceCsvWriter::write(const Trace& block, int firstRow) {
  // The first row k ≥ firstRow with k mod every = 0, as an index into the block.
  const int offset = (every_ - firstRow % every_) % every_;
  for (int j = offset; j < block.rows(); j += every_) {
    appendRow(block, j, block_);
    ++rows_;
    if (block_.size() >= kBlockBytes) flush();
  }
}

void TraceCsvWriter::flush() {
  if (block_.empty()) return;
  out_.write(block_.data(), static_cast<std::streamsize>(block_.size()));
  block_.clear();
}

}  // namespace posturelab
