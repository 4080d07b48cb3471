// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_json_error.hpp"

#include <algorithm>

namespace posturelab {

std::string malformedJsonMessage(const nlohmann::json::parse_error& error) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error …"
  const std::string message = error.what();
  const auto at = message.find("at line ");
  if (at != std::string::npos) return "malformed JSON " + message.substr(at);
  return "malformed JSON at byte " + std::to_string(error.byte) + ": " + message;
}

std::string malformedJsonMessage(const nlohmann::json::exception& error, std::string_view text) {
  // e.g. "[json.exception.out_of_range.406] number overflow parsing '1e400'".
  std::string message = error.what();
  const auto bracket = message.find("] ");
  if (bracket != std::string::npos) message = message.substr(bracket + 2);
  const auto open = message.find('\'');
  const auto close = message.rfind('\'');
  if (open != std::string::npos && close > open) {
    const auto at = text.find(message.substr(open + 1, close - open - 1));
    if (at != std::string_view::npos) {
      const auto before = text.substr(0, at);
      const auto line = 1 + std::count(before.begin(), before.end(), '\n');
      const auto lineStart = before.rfind('\n');
      const auto column = at - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
      return "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + message;
    }
  }
  return "malformed JSON: " + message;
}

}  // namespace posturelab
