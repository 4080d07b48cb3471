// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/xml_text.hpp"

#include <charconv>

namespace posturelab::xml {

std::string number(double value) {
  char buffer[64];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
  return std::string(buffer, written.ptr);
}

std::string attribute(std::string_view text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&apos;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

std::string comment(std::string_view text) {
  std::string safe;
  for (char c : text) {
    if (c == '\n' || c == '\r') c = ' ';
    if (c == '-' && !safe.empty() && safe.back() == '-') safe += ' ';
    safe += c;
  }
  if (!safe.empty() && safe.back() == '-') safe += ' ';
  return safe;
}

}  // namespace posturelab::xml
