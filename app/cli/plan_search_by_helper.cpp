// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// posturelab-cli's `plan` without OMPL: every `plan` command line is handed to the helper
/// before its action runs (app/cli/helper_hand_over.hpp), so this is reached only if that
/// hand-over was skipped, and says so.

#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/plan_search.hpp"

namespace posturelab::cli {

int runPlan(const PlanOptions&, const CommandIo& io) {
  io.err << "posturelab-cli plan: planning is done by posturelab-cli-full, which did not take over\n";
  return kExitFailure;
}

}  // namespace posturelab::cli
