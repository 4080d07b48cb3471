// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posturelab-cli: the headless front. The command line is parsed by CLI11; each subcommand
/// lives in its own command_*.cpp (app/cli/command.hpp).

#include <iosfwd>
#include <string>
#include <vector>

#include "posturelab/core/result.hpp"

namespace posturelab::cli {

/// Exit codes shared by every subcommand (docs/command-line.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,   ///< the input was well formed but the answer is "no" (unreachable, diverged)
  kExitBadInput = 2,  ///< anything the user gave wrong: arguments, values, an invalid file
};

/// The exit code of an engine failure, by its kind (never by its wording): invalid input and a
/// run refused for its memory budget kExitBadInput; a failed write or read, no answer
/// (infeasible), a divergence, a cancel or an output another process is writing kExitFailure.
constexpr ExitCode exitCodeOf(FailureKind kind) {
  switch (kind) {
    case FailureKind::InvalidInput:
    case FailureKind::Memory:
      return kExitBadInput;
    case FailureKind::Io:
    case FailureKind::Cancelled:
    case FailureKind::Infeasible:
    case FailureKind::Diverged:
    case FailureKind::Busy:
      return kExitFailure;
  }
  return kExitFailure;
}

/// Runs `posturelab-cli <args…>` (args exclude the program name): reads standard input from
/// `in` (SCENE "-"), writes results to `out` and notes and one-line reasons to `err`;
/// returns the process exit code.
int runCli(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);
/// The same with std::cin as standard input.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The help of `posturelab-cli` (empty `command`) or of one of its commands, as --help prints it.
std::string cliHelp(const std::string& command = {});

}  // namespace posturelab::cli
