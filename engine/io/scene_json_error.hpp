// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// nlohmann's parse errors in the words of a scene-file message: "malformed JSON at line L,
/// column C: <reason>", without the library's "[json.exception.…]" prefix.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace posturelab {

/// The message for a syntax error nlohmann reported (its line and column are kept; without
/// them, the byte offset is given).
std::string malformedJsonMessage(const nlohmann::json::parse_error& error);
/// The message for any other nlohmann error while parsing `text`, e.g. "number overflow parsing
/// '1e400'", which comes without a position: the quoted literal is found in `text` and its line
/// and column are given.
std::string malformedJsonMessage(const nlohmann::json::exception& error, std::string_view text);

}  // namespace posturelab
