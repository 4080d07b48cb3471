// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One posturelab-cli subcommand = one command_<name>.cpp defining `define<Name>`, declared
/// below and listed once in commands.cpp. `define<Name>` adds the command's options and
/// positionals to its CLI11 subcommand (bound to a struct it owns, with cli_options.hpp's
/// checks) and returns the action that runs once the whole command line parsed:
///
///     CommandAction defineFk(CLI::App& command) {
///       auto options = std::make_shared<FkOptions>();
///       addEqualLinkArmOptions(command, options->arm);
///       command.add_option("--posture", options->posture, "…")->expected(3)->required() …;
///       return [options](const CommandIo& io) { …; return kExitOk; };
///     }
///
/// CLI11 answers --help, refuses unknown options and bad values (exit 2, one line) before
/// the action runs; the action checks what depends on more than one option or on the scene.

#include <functional>
#include <iosfwd>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace posturelab::cli {

/// Where a command reads standard input (SCENE "-") and writes results (`out`) and notes,
/// warnings and one-line reasons (`err`, never `out`).
struct CommandIo {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
};

/// What a command does once its arguments are parsed; returns the process exit code.
using CommandAction = std::function<int(const CommandIo& io)>;

/// A subcommand: its name, the sentence the command list shows, and its definition.
struct Command {
  std::string_view name;
  std::string_view summary;
  CommandAction (*define)(CLI::App& command);
};

/// Every subcommand in the order `posturelab-cli --help` lists them (commands.cpp).
const std::vector<Command>& commands();

CommandAction defineIk(CLI::App& command);
CommandAction defineFk(CLI::App& command);
CommandAction defineValidate(CLI::App& command);
CommandAction defineRun(CLI::App& command);
CommandAction definePlan(CLI::App& command);
CommandAction defineTrackTip(CLI::App& command);
CommandAction defineRetime(CLI::App& command);
CommandAction defineStability(CLI::App& command);
CommandAction defineSweep(CLI::App& command);
CommandAction defineSweepMerge(CLI::App& command);
CommandAction defineExport(CLI::App& command);
CommandAction defineReport(CLI::App& command);
CommandAction defineRender(CLI::App& command);

}  // namespace posturelab::cli
