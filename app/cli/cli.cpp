// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/cli.hpp"

#include <iostream>
#include <memory>
#include <utility>

#include <CLI/CLI.hpp>

#include "app/cli/command.hpp"
#include "app/cli/help_formatter.hpp"
#include "app/cli/helper_hand_over.hpp"
#include "app/cli/shell_completion.hpp"

namespace posturelab::cli {
namespace {

constexpr const char* kProgram = "posturelab-cli";

/// The parser of the whole command line with every subcommand defined on it.
struct CommandLine {
  CLI::App app{"posturelab-cli — PostureLab without a window: kinematics, runs, validation "
               "and planning of curve-constrained hyper-redundant arms",
               kProgram};
  std::vector<std::pair<CLI::App*, CommandAction>> actions;

  CommandLine() {
    app.formatter(std::make_shared<HelpFormatter>());
    app.set_help_flag("-h,--help", "print this help and exit");
    app.set_version_flag("--version", std::string(kProgram) + " " + POSTURELAB_VERSION,
                         "print the version and exit");
    app.require_subcommand(1);
    app.footer(
        "Lengths are in metres, angles in radians. Exit status: 0 ok (a collision is a run "
        "status), 1 no answer (unreachable target, diverged run, no path found), 2 bad input "
        "(an unknown option, a bad value, an invalid scene file).\n"
        "posturelab-cli COMMAND --help shows the options of one command.");
    for (const Command& command : commands()) {
      CLI::App* sub = app.add_subcommand(std::string(command.name), std::string(command.summary));
      sub->group("Commands");
      sub->set_help_flag("-h,--help", "print this help and exit");
      actions.emplace_back(sub, command.define(*sub));
    }
  }

  /// The subcommand named on the command line, if any.
  CLI::App* selected() const {
    for (const auto& [sub, action] : actions)
      if (sub->parsed()) return sub;
    return nullptr;
  }

  const Command* find(const std::string& name) const {
    for (const Command& command : commands())
      if (command.name == name) return &command;
    return nullptr;
  }
};

/// One line for a parse error: unknown options and stray words named, CLI11's reason otherwise.
std::string reason(const CLI::ParseError& error, const CLI::App* sub) {
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr && sub != nullptr) {
    const std::vector<std::string> extras = sub->remaining();
    for (const std::string& word : extras)
      if (word.size() > 1 && word.front() == '-') return "unknown option " + word;
    if (!extras.empty()) return "unexpected argument '" + extras.front() + "'";
  }
  return error.what();
}

}  // namespace

bool needsHelper(const CLI::App& command) {
  if (command.get_name() == "plan" || command.get_name() == "render") return true;
  for (const char* name : {"--plots", "--plot-size", "--plot-dpi", "--plot-joint", "--plot-log"})
    if (const CLI::Option* option = command.get_option_no_throw(name); option != nullptr && option->count() > 0)
      return true;
  return false;
}

std::string cliHelp(const std::string& command) {
  CommandLine line;
  if (command.empty()) return line.app.help();
  for (const auto& [sub, action] : line.actions)
    if (sub->get_name() == command) return sub->help(kProgram);
  return {};
}

int runCli(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  CommandLine line;
  if (args.empty()) {
    err << line.app.help();
    return kExitBadInput;
  }
  if (args.size() == 2 && args.front() == "--completion") {  // for the build: not in --help
    const auto shell = shellFromName(args[1]);
    if (!shell) {
      err << kProgram << ": --completion: unknown shell '" << args[1] << "' (bash, zsh)\n";
      return kExitBadInput;
    }
    out << completionScript(line.app, kProgram, *shell);
    return kExitOk;
  }
  if (args.front() == "help") {  // "posturelab-cli help [COMMAND]"
    const std::string topic = args.size() > 1 ? args[1] : std::string();
    if (!topic.empty() && line.find(topic) == nullptr) {
      err << kProgram << ": unknown command '" << topic << "' (try --help)\n";
      return kExitBadInput;
    }
    out << cliHelp(topic);
    return kExitOk;
  }
  if (args.front().front() != '-' && line.find(args.front()) == nullptr) {
    err << kProgram << ": unknown command '" << args.front() << "' (try --help)\n";
    return kExitBadInput;
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    line.app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << line.app.help();  // the selected subcommand's help, if one was named
    return kExitOk;
  } catch (const CLI::CallForVersion& version) {
    out << version.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& error) {
    const CLI::App* sub = line.selected();
    err << kProgram << (sub != nullptr ? " " + sub->get_name() : std::string()) << ": "
        << reason(error, sub) << "\n";
    return kExitBadInput;
  }
  // Figures are drawn where Qt is linked, plans made where OMPL is: before anything is read.
  if (const CLI::App* sub = line.selected(); sub != nullptr && needsHelper(*sub))
    if (const std::optional<int> code = handOverToHelper(args, err)) return *code;
  for (const auto& [sub, action] : line.actions)
    if (sub->parsed()) return action(CommandIo{in, out, err});
  err << kProgram << ": no command given (try --help)\n";
  return kExitBadInput;
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return runCli(args, std::cin, out, err);
}

}  // namespace posturelab::cli
