// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Text placed into an HTML page, escaped for where it lands, so that nothing of a scene
/// (its name, obstacle names, unknown keys) becomes markup or script in a report.

#include <string>
#include <string_view>

namespace posturelab::html {

/// Text safe as HTML element content and inside a quoted attribute: & < > " ' as entities.
std::string text(std::string_view text);
/// JSON text safe inside <script type="application/json">…</script>: every <, >, & and the
/// line separators U+2028 and U+2029 written as \u escapes. Outside strings JSON has none of
/// them, so the result is the same JSON value, and it contains no "</script" or "<!--".
std::string scriptJson(std::string_view json);
/// The Content-Security-Policy source of a hash: "'sha256-<base64 of the digest>'" from the
/// 64 hexadecimal digits of a SHA-256 digest.
std::string cspHashSource(std::string_view sha256Hex);

}  // namespace posturelab::html
