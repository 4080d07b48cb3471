// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/trace_csv.hpp"

#include <charconv>
#include <ostream>

#include "engine/core/atomic_file.hpp"

namespace posturelab {

namespace {

/// Appends the header line (names joined by ',' and '\n') to `text`.
void appendHeader(const Trace& trace, std::string& text) {
  const auto names = trace.header();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c > 0) text += ',';
    text += names[c];
  }
  text += '\n';
}

/// Appends row k: 17 significant digits, shortest of fixed/scientific ("%.17g").
void appendRow(const Trace& trace, int k, std::string& text) {
  char buffer[64];
  const double* row = trace.row(k);
  for (int c = 0; c < trace.columns(); ++c) {
    if (c > 0) text += ',';
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, row[c], std::chars_format::general, 17);
    text.append(buffer, written.ptr);
  }
  text += '\n';
}

}  // namespace

std::string traceToCsv(const Trace& trace) {
  std::string text;
  appendHeader(trace, text);
  text.reserve(text.size() + static_cast<std::size_t>(trace.rows()) *
                                 static_cast<std::size_t>(trace.columns()) * 24);
  for (int k = 0; k < trace.rows(); ++k) appendRow(trace, k, text);
  return text;
}

void writeTraceCsv(const Trace& trace, std::ostream& out) {
  std::string text;
  appendHeader(trace, text);
  for (int k = 0; k < trace.rows() && out; ++k) {
    appendRow(trace, k, text);
    // Write in blocks of about 1 MB: few stream calls, bounded memory.
    if (text.size() >= (std::size_t{1} << 20)) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

Result<std::monostate> saveTraceCsv(const Trace& trace, const std::string& path) {
  return writeFileAtomically(path, traceToCsv(trace));
}

}  // namespace posturelab
