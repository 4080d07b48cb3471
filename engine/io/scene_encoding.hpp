// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Recognising scene text that is not UTF-8 before it is parsed, so that a file saved as
/// UTF-16 or UTF-32 is refused with its encoding named, not as malformed JSON.

#include <string_view>

namespace posturelab {

/// "UTF-16" or "UTF-32" when `text` is in one of them (by its byte-order mark, or by the zero
/// bytes that UTF-16/32 put around ASCII in the first 2 or 4 bytes); nullptr when it may be
/// UTF-8 (a UTF-8 byte-order mark included).
const char* foreignEncoding(std::string_view text);

}  // namespace posturelab
