// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posturelab-cli: the headless front. Each subcommand lives in its own command_*.cpp.

#include <iosfwd>
#include <string>
#include <vector>

namespace posturelab::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,   ///< the input was well formed but the answer is "no" (unreachable, diverged)
  kExitBadInput = 2,  ///< bad arguments or an invalid file
};

/// Runs `posturelab-cli <args…>` (args exclude the program name); writes results to `out`
/// and one-line reasons to `err`; returns the process exit code.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Subcommands: the words after the subcommand name.
int commandIk(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int commandFk(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int commandRun(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// `validate SCENE`: one-line summary on `out` and 0, or one line naming the key on `err` and 2.
int commandValidate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// `plan SCENE --goal-tip X Y | --goal-posture A1 A2 ALPHA0 …`: a collision-free posture path.
int commandPlan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
/// `track-tip SCENE --tip-path PATH.csv [--clearance M] [--samples K] --out OUT.json`: a posture
/// path that makes the desired tip follow a polyline (engine/planning/tip_path_tracker.hpp).
int commandTrackTip(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace posturelab::cli
