// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/trace_csv.hpp"

#include <charconv>

#include "engine/core/atomic_file.hpp"

namespace posturelab {

std::string traceToCsv(const Trace& trace) {
  std::string text;
  const auto names = trace.header();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c > 0) text += ',';
    text += names[c];
  }
  text += '\n';
  text.reserve(text.size() + static_cast<std::size_t>(trace.rows()) *
                                 static_cast<std::size_t>(trace.columns()) * 24);
  char buffer[64];
  for (int k = 0; k < trace.rows(); ++k) {
    const double* row = trace.row(k);
    for (int c = 0; c < trace.columns(); ++c) {
      if (c > 0) text += ',';
      // 17 significant digits, shortest of fixed/scientific ("%.17g").
      const auto written =
          std::to_chars(buffer, buffer + sizeof buffer, row[c], std::chars_format::general, 17);
      text.append(buffer, written.ptr);
    }
    text += '\n';
  }
  return text;
}

Result<std::monostate> saveTraceCsv(const Trace& trace, const std::string& path) {
  return writeFileAtomically(path, traceToCsv(trace));
}

}  // namespace posturelab
