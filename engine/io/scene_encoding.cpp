// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_encoding.hpp"

namespace posturelab {

const char* foreignEncoding(std::string_view text) {
  // Byte k of the text, or 0x100 (no byte value) past its end.
  auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0x100u; };
  if (byte(0) == 0x00 && byte(1) == 0x00 && byte(2) == 0xFE && byte(3) == 0xFF) return "UTF-32";
  if (byte(0) == 0xFF && byte(1) == 0xFE && byte(2) == 0x00 && byte(3) == 0x00) return "UTF-32";
  if ((byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0xFF && byte(1) == 0xFE)) return "UTF-16";
  // JSON starts with an ASCII character: UTF-32 writes it as one non-zero byte and three zeros
  // (either order), UTF-16 as one non-zero byte and one zero.
  if (text.size() >= 4 && byte(0) != 0 && byte(1) == 0 && byte(2) == 0 && byte(3) == 0) return "UTF-32";
  if (text.size() >= 4 && byte(0) == 0 && byte(1) == 0 && byte(2) == 0 && byte(3) != 0) return "UTF-32";
  if (text.size() >= 2 && ((byte(0) == 0) != (byte(1) == 0))) return "UTF-16";
  return nullptr;
}

}  // namespace posturelab
