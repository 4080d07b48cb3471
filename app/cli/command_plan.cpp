// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli plan: a collision-free posture path into a scene's waypoints (the options;
// the search is plan_search.cpp).
#include <memory>

#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/plan_search.hpp"
#include "app/cli/progress_line.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::cli {
namespace {

const std::vector<std::string> kPlanners = {"rrt-connect", "rrt", "rrt-star", "prm", "kpiece"};

}  // namespace

CommandAction definePlan(CLI::App& command) {
  auto options = std::make_shared<PlanOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--goal-tip", options->goalTip,
                     "tip target [m]; the planner picks α0 in its reachable interval (the "
                     "arm's redundancy)")
      ->option_text("X Y")
      ->expected(2)
      ->check(numberBetween(-kMaxSceneExtent, kMaxSceneExtent, "m"));
  command.add_option("--goal-posture", options->goalPosture, "goal posture (a1, a2, α0) [rad]")
      ->option_text("A1 A2 ALPHA0")
      ->expected(3)
      ->check(numberBetween(-kMaxPostureMagnitude, kMaxPostureMagnitude, "rad"));
  command.add_option("--seed", options->request.seed, "random seed: the same seed, the same path")
      ->option_text("N")
      ->default_str(std::to_string(options->request.seed))
      ->check(integerBetween(0, 4294967295LL));
  command.add_option("--time-limit", options->request.timeLimit, "search time [s], > 0")
      ->option_text("S")
      ->default_str(CLI::detail::to_string(options->request.timeLimit))
      ->check(positiveNumber());
  command.add_option("--planner", options->planner, "OMPL planner: " + joinNames(kPlanners))
      ->option_text("NAME")
      ->default_str(options->planner)
      ->check(oneOf(kPlanners, "planner"));
  command.add_option("--margin", options->request.clearanceMargin,
                     "least link–obstacle gap of a valid posture [m], ≥ 0")
      ->option_text("M")
      ->default_str(CLI::detail::to_string(options->request.clearanceMargin))
      ->check(nonNegativeNumber());
  addProgressOption(command, options->progress);
  command.add_option("--out", options->outPath,
                     "write the scene with the planned waypoints to SCENE_OUT (atomically)")
      ->option_text("SCENE_OUT");
  command.footer(
      "Give exactly one of --goal-tip and --goal-posture. Prints {\"waypoints\", "
      "\"interpolation\", \"goal_posture\", \"min_clearance\", \"search_states\", "
      "\"refinements\", \"plan_seconds\"[, \"out\"]}; exit 1 if no path is found.");
  return [options](const CommandIo& io) { return runPlan(*options, io); };
}

}  // namespace posturelab::cli
