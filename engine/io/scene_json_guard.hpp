// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The first step of reading a scene file: JSON text to a document, watched while it is built.
/// Nesting deeper than kMaxJsonDepth, more than kMaxJsonValues values and a key given twice in
/// one object are refused with the JSON pointer of where they happened; malformed text with
/// its line and column (engine/io/scene_json_error.hpp). The document keeps every object's
/// members in file order. Linear in the text and without recursion, so no file can make the
/// parse quadratic or deep.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// JSON nesting deeper than this is refused while parsing [levels]. A scene needs 4
/// (document → obstacles → polygon → points → point); unknown keys get room to spare.
/// The limit keeps every later walk over the document (dump, copy) far from the stack's end.
inline constexpr int kMaxJsonDepth = 256;
/// A document with more JSON values than this is refused while parsing. The largest valid
/// scene (100 000 per-link objects, 100 000 waypoints, obstacles) has about 10⁶; a parsed value
/// costs ≈ 16–64 bytes, so this bounds the parse at a few hundred MB.
inline constexpr std::size_t kMaxJsonValues = 8'000'000;

/// `text` as a document, or the one-line reason it is refused, e.g.
/// "/x/k1: duplicate key (given twice in one object)" or "malformed JSON at line 3, column 5: …".
Result<nlohmann::ordered_json> parseGuardedJson(std::string_view text);

/// A kept unknown value (the JSON text the reader stored, ExtraKeys) back as a value, in
/// linear time; text that is not JSON gives a discarded value (as Json::parse(text, nullptr,
/// false) does).
nlohmann::ordered_json parseKeptJson(const std::string& text);

}  // namespace posturelab
