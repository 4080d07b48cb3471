// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/html_text.hpp"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <vector>

#include "posturelab/io/xml_text.hpp"

namespace posturelab::html {

std::string text(std::string_view text) { return xml::attribute(text); }

std::string scriptJson(std::string_view json) {
  std::string safe;
  safe.reserve(json.size() + json.size() / 16);
  for (std::size_t k = 0; k < json.size(); ++k) {
    const char c = json[k];
    if (c == '<') {
      safe += "\\u003c";
    } else if (c == '>') {
      safe += "\\u003e";
    } else if (c == '&') {
      safe += "\\u0026";
    } else if (c == '\xE2' && k + 2 < json.size() && json[k + 1] == '\x80' &&
               (json[k + 2] == '\xA8' || json[k + 2] == '\xA9')) {
      // U+2028 / U+2029 in UTF-8: E2 80 A8 / E2 80 A9
      safe += json[k + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      k += 2;
    } else {
      safe += c;
    }
  }
  return safe;
}

std::string cspHashSource(std::string_view sha256Hex) {
  std::vector<unsigned char> digest;
  auto nibble = [](char c) { return c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10; };
  for (std::size_t k = 0; k + 1 < sha256Hex.size(); k += 2)
    digest.push_back(static_cast<unsigned char>(nibble(sha256Hex[k]) * 16 + nibble(sha256Hex[k + 1])));
  // 6 bits of the digest per base64 character: ⌈8·bytes/6⌉ characters, '=' padding to a
  // multiple of 4. The input is zero-padded to whole 3-byte groups, so the encoder never
  // reads past its end.
  const std::size_t characters = (digest.size() * 8 + 5) / 6;
  digest.resize((digest.size() + 2) / 3 * 3, 0);
  using namespace boost::archive::iterators;
  using Base64 = base64_from_binary<transform_width<const unsigned char*, 6, 8>>;
  std::string encoded(Base64(digest.data()), Base64(digest.data() + digest.size()));
  encoded.resize(characters);
  encoded.append((4 - encoded.size() % 4) % 4, '=');
  return "'sha256-" + encoded + "'";
}

}  // namespace posturelab::html
