// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Text a user gave (a JSON key, an obstacle's name, an unknown enum name) made safe to put
/// into a one-line message: every message the engine returns is a single line, so control
/// characters are written as escapes, and a very long text is cut.

#include <cstddef>
#include <string>
#include <string_view>

namespace posturelab {

/// Longest user text kept in a message [bytes]; longer text is cut and ends with "...".
inline constexpr std::size_t kMessageTextBytes = 64;

/// `text` with each control character (U+0000–U+001F, U+007F) written as a JSON-style escape
/// (`\n`, `\t`, `\r`, `\b`, `\f`, or `\u00XX`), cut after `maxBytes` bytes at a UTF-8 character boundary
/// (then "..." follows). Everything else, including UTF-8, is kept as given.
std::string printableText(std::string_view text, std::size_t maxBytes = kMessageTextBytes);

}  // namespace posturelab
