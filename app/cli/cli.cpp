// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/cli.hpp"

#include <functional>
#include <ostream>

namespace posturelab::cli {
namespace {

struct Subcommand {
  const char* name;
  const char* usage;
  const char* summary;
  std::function<int(const std::vector<std::string>&, std::ostream&, std::ostream&)> run;
};

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> table = {
      {"ik", "ik --links N --link-length L --x X --y Y --alpha0 A [--branch +|-] [--exact-tip]",
       "inverse kinematics of the serpenoid arm (paper eq. 5, 6); JSON on stdout", commandIk},
      {"fk", "fk --links N --link-length L --posture A1 A2 ALPHA0",
       "forward kinematics of a posture: joint angles, joint positions, tip; JSON on stdout",
       commandFk},
      {"validate", "validate SCENE",
       "check a scene file; one-line summary on stdout (exit 0) or the key and reason on stderr (exit 2)",
       commandValidate},
      {"run",
       "run SCENE [--controller NAME|all] [--plant rigid|box2d] [--out DIR] "
       "[--plots png,pdf,svg [--plot-size WxH] [--plot-dpi D] [--plot-joint J|all] [--plot-log]]",
       "simulate a scene (default: its own controller; all = open-loop, pd, feedforward, "
       "computed-torque) and print a table; only with --out are DIR/trace-<controller>.csv and "
       "DIR/summary.json written; --plots adds the workbench's figures DIR/torques-<controller>.FMT "
       "and DIR/errors.FMT (size in px at 96 dpi, default 1000x600; --plot-dpi scales PNG pixels "
       "and sets the vector page size); a collision is reported as a status; exit 1 if a run diverged",
       commandRun},
      {"plan",
       "plan SCENE --goal-tip X Y | --goal-posture A1 A2 ALPHA0 [--seed N] [--time-limit S] "
       "[--planner NAME] [--margin M] [--out SCENE_OUT]",
       "plan a collision-free posture path from the scene's first waypoint (OMPL, the arm's "
       "redundancy for tip goals); writes SCENE_OUT with the planned waypoints, or prints them; "
       "exit 1 if no path is found",
       commandPlan},
      {"track-tip", "track-tip SCENE --tip-path PATH.csv [--clearance M] [--samples K] --out OUT.json",
       "a posture path whose desired tip follows the polyline of PATH.csv (header x,y, >= 2 rows [m]) "
       "through the arm's redundancy: through every point to 1e-6 m, within 2 mm between them, alpha0 "
       "chosen for the largest clearance (>= M, default 0.005 m) from obstacles and itself, K alpha0 "
       "samples per branch (default 64); writes OUT.json (the scene with its path replaced) and prints "
       "a JSON summary; exit 1 naming the point or segment if it cannot be tracked",
       commandTrackTip},
  };
  return table;
}

void printHelp(std::ostream& out) {
  out << "posturelab-cli — headless front of PostureLab (curve-constrained hyper-redundant arms)\n\n"
         "usage: posturelab-cli <command> [options]\n\ncommands:\n";
  for (const auto& command : subcommands())
    out << "  " << command.usage << "\n      " << command.summary << "\n";
  out << "\nLengths are in metres, angles in radians. Exit status: 0 ok, 1 no answer "
         "(unreachable target, diverged run), 2 bad input.\n"
         "posturelab-cli <command> --help shows the usage of one command.\n";
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args.front() == "--help" || args.front() == "-h" || args.front() == "help") {
    printHelp(args.empty() ? err : out);
    return args.empty() ? kExitBadInput : kExitOk;
  }
  for (const auto& command : subcommands()) {
    if (args.front() != command.name) continue;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const auto& word : rest) {
      if (word == "--help" || word == "-h") {
        out << "usage: posturelab-cli " << command.usage << "\n  " << command.summary << "\n";
        return kExitOk;
      }
    }
    return command.run(rest, out, err);
  }
  err << "posturelab-cli: unknown command '" << args.front() << "' (try --help)\n";
  return kExitBadInput;
}

}  // namespace posturelab::cli
