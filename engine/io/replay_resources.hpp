// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The interactive replay's page template, script and style: the files of resources/report/
/// built into the library (cmake/EmbedText.cmake), so that the engine writes a report without
/// reading anything at run time.

#include <string_view>

namespace posturelab {

/// A file built into the program.
struct EmbeddedText {
  std::string_view text;    ///< the file's bytes as they are in the source tree
  std::string_view sha256;  ///< SHA-256 of `text`, 64 lower-case hexadecimal digits
};

/// resources/report/replay.html: the page with its @FIELD@ placeholders.
EmbeddedText replayPageTemplate();
/// resources/report/replay.js: the page's one script.
EmbeddedText replayScript();
/// resources/report/replay.css: the page's one style sheet.
EmbeddedText replayStyle();

}  // namespace posturelab
