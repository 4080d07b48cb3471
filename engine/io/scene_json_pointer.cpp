// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_json_pointer.hpp"

#include "posturelab/core/message_text.hpp"

namespace posturelab {

std::string childPointer(const std::string& pointer, std::string_view key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer + "/" + printableText(escaped);
}

std::string childPointer(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

}  // namespace posturelab
