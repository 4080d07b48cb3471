// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/help_formatter.hpp"

#include <sstream>
#include <vector>

namespace posturelab::cli {

std::size_t displayWidth(const std::string& text) {
  std::size_t columns = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0u) != 0x80u) ++columns;  // not a continuation byte
  return columns;
}

std::string wrapText(const std::string& text, std::size_t width, std::size_t indent) {
  // kUnbreakableSpace keeps its neighbours on one line and is written as a space.
  const std::size_t budget = width > indent ? width - indent : 1;
  const std::string margin(indent, ' ');
  std::string wrapped;
  std::size_t used = 0;  // columns on the current line after the margin
  bool lineHasWords = false;
  auto newLine = [&] {
    wrapped += '\n';
    wrapped += margin;
    used = 0;
    lineHasWords = false;
  };
  std::istringstream paragraphs(text);
  std::string paragraph;
  bool firstParagraph = true;
  while (std::getline(paragraphs, paragraph)) {
    if (!firstParagraph) newLine();
    firstParagraph = false;
    std::istringstream words(paragraph);
    std::string word;
    while (words >> word) {
      const std::size_t columns = displayWidth(word);
      if (lineHasWords && used + 1 + columns > budget) newLine();
      if (lineHasWords) {
        wrapped += ' ';
        ++used;
      }
      for (const char c : word) wrapped += c == kUnbreakableSpace ? ' ' : c;
      used += columns;
      lineHasWords = true;
    }
  }
  return wrapped;
}

namespace {

/// "  NAME   description…" with the description from kHelpDescriptionColumn, wrapped.
std::string twoColumns(const std::string& name, const std::string& description) {
  std::string line = "  " + name;
  if (description.empty()) return line + "\n";
  const std::size_t used = displayWidth(line);
  if (used + 1 > kHelpDescriptionColumn) {
    line += "\n";
    line += std::string(kHelpDescriptionColumn, ' ');
  } else {
    line += std::string(kHelpDescriptionColumn - used, ' ');
  }
  return line + wrapText(description, kHelpWidth, kHelpDescriptionColumn) + "\n";
}

}  // namespace

HelpFormatter::HelpFormatter() {
  column_width(kHelpDescriptionColumn);
  label("SUBCOMMAND", "COMMAND");
}

std::string HelpFormatter::make_option(const CLI::Option* option, bool isPositional) const {
  return twoColumns(make_option_name(option, isPositional) + make_option_opts(option),
                    make_option_desc(option));
}

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
  if (option->get_positional()) return {};
  // A flag takes no value: nothing beside its name (CLI11's own text would list its "Needs:"
  // and "Excludes:" there, which the description says in words).
  const bool flag = option->get_expected_max() == 0 || option->get_type_size_max() == 0;
  if (option->get_option_text().empty() && flag) return {};
  return option->get_option_text().empty() ? CLI::Formatter::make_option_opts(option)
                                           : " " + option->get_option_text();
}

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
  std::string description = option->get_description();
  // "(default: 1)" stays on one line.
  auto unbreakable = [](std::string text) {
    for (char& c : text)
      if (c == ' ') c = kUnbreakableSpace;
    return text;
  };
  if (option->get_required() && !option->get_positional()) description += " " + unbreakable("(required)");
  if (!option->get_default_str().empty())
    description += " " + unbreakable("(default: " + option->get_default_str() + ")");
  return description;
}

std::string HelpFormatter::make_subcommand(const CLI::App* command) const {
  return twoColumns(command->get_display_name(true), command->get_description());
}

std::string HelpFormatter::make_description(const CLI::App* app) const {
  const std::string description = app->get_description();
  return description.empty() ? std::string() : wrapText(description, kHelpWidth) + "\n";
}

std::string HelpFormatter::make_footer(const CLI::App* app) const {
  const std::string footer = app->get_footer();
  return footer.empty() ? std::string() : wrapText(footer, kHelpWidth) + "\n";
}

}  // namespace posturelab::cli
