// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// JSON pointers (RFC 6901) of a scene file's keys as its messages write them, e.g.
/// "/obstacles/1/radius": one line whatever the keys hold.

#include <cstddef>
#include <string>
#include <string_view>

namespace posturelab {

/// The pointer of member `key` of the value at `pointer`: '~' written "~0" and '/' "~1"
/// (RFC 6901), then control characters escaped and a long key cut (printableText,
/// engine/core/message_text.hpp), so that a key such as "a\nb" cannot break a message in two.
std::string childPointer(const std::string& pointer, std::string_view key);
/// The pointer of entry `index` (0-based) of the array at `pointer`.
std::string childPointer(const std::string& pointer, std::size_t index);

}  // namespace posturelab
