// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// `posturelab-cli plan`: its parsed options (command_plan.cpp defines them) and the search
/// (plan_search.cpp, the one CLI source that links OMPL). posturelab-cli itself hands `plan` to
/// its helper (app/cli/helper_hand_over.hpp) and links plan_search_by_helper.cpp instead.

#include <string>
#include <vector>

#include "app/cli/command.hpp"
#include "posturelab/planning/posture_planner.hpp"

namespace posturelab::cli {

/// What `plan` was given.
struct PlanOptions {
  std::string scenePath;
  std::vector<double> goalTip;      ///< (x, y) [m], or empty
  std::vector<double> goalPosture;  ///< (a1, a2, α0) [rad], or empty
  PlanRequest request;              ///< seed, time limit, margin
  std::string planner = std::string(toString(PlanRequest{}.algorithm));
  std::string outPath;              ///< planned scene file, or empty: print only
  bool progress = false;            ///< --progress: one updating line on stderr
};

/// Plans, prints the JSON answer (and writes --out); the process exit code.
int runPlan(const PlanOptions& options, const CommandIo& io);

}  // namespace posturelab::cli
