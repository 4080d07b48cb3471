// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/message_text.hpp"

#include <array>

namespace posturelab {

std::string printableText(std::string_view text, std::size_t maxBytes) {
  bool cut = false;
  if (text.size() > maxBytes) {
    std::size_t end = maxBytes;
    // Back up over UTF-8 continuation bytes (10xxxxxx) so that no character is split.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0u) == 0x80u) --end;
    text = text.substr(0, end);
    cut = true;
  }
  std::string result;
  result.reserve(text.size() + 3);
  constexpr std::array<char, 16> kHex{'0', '1', '2', '3', '4', '5', '6', '7',
                                      '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '\n': result += "\\n"; continue;
      case '\t': result += "\\t"; continue;
      case '\r': result += "\\r"; continue;
      case '\b': result += "\\b"; continue;
      case '\f': result += "\\f"; continue;
      default: break;
    }
    if (byte < 0x20u || byte == 0x7Fu) {
      result += "\\u00";
      result += kHex[byte >> 4u];
      result += kHex[byte & 0x0Fu];
    } else {
      result += c;
    }
  }
  if (cut) result += "...";
  return result;
}

}  // namespace posturelab
