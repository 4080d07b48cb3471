// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The help text of posturelab and posturelab-cli: CLI11's layout, wrapped to 80 columns,
/// with each option's default after its description. help2man turns it into the man pages.

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

namespace posturelab::cli {

/// Width of every help line [columns].
inline constexpr std::size_t kHelpWidth = 80;
/// Column where option and command descriptions start [columns].
inline constexpr std::size_t kHelpDescriptionColumn = 28;

/// A space wrapText never breaks a line at (written out as ' ').
inline constexpr char kUnbreakableSpace = '\x1f';

/// Greedy word wrap of `text` to lines of at most `width` columns (UTF-8 code points; a word
/// longer than `width` gets a line of its own). '\n' in `text` starts a new line; every line
/// but the first starts with `indent` spaces, which count towards `width`.
std::string wrapText(const std::string& text, std::size_t width, std::size_t indent = 0);

/// Columns `text` takes on a terminal: its UTF-8 code points.
std::size_t displayWidth(const std::string& text);

/// CLI11 formatter: "name   description (default: X)" with descriptions wrapped at column
/// kHelpDescriptionColumn, application descriptions and footers wrapped to kHelpWidth.
/// Options show their value as given by Option::option_text (e.g. "--posture A1 A2 ALPHA0").
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter();
  std::string make_option(const CLI::Option* option, bool isPositional) const override;
  std::string make_option_opts(const CLI::Option* option) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
  std::string make_subcommand(const CLI::App* command) const override;
  std::string make_description(const CLI::App* app) const override;
  std::string make_footer(const CLI::App* app) const override;
};

}  // namespace posturelab::cli
