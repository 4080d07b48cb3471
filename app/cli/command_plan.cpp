// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli plan: a collision-free posture path into a scene's waypoints.
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/json_output.hpp"
#include "app/cli/progress_line.hpp"
#include "engine/io/scene_json.hpp"
#include "engine/model/scene.hpp"
#include "engine/planning/posture_planner.hpp"

namespace posturelab::cli {
namespace {

const std::vector<std::string> kPlanners = {"rrt-connect", "rrt", "rrt-star", "prm", "kpiece"};

struct PlanOptions {
  std::string scenePath;
  std::vector<double> goalTip;      ///< (x, y) [m], or empty
  std::vector<double> goalPosture;  ///< (a1, a2, α0) [rad], or empty
  PlanRequest request;              ///< seed, time limit, margin
  std::string planner = std::string(toString(PlanRequest{}.algorithm));
  std::string outPath;              ///< planned scene file, or empty: print only
  bool progress = false;            ///< --progress: one updating line on stderr
};

int badInput(std::ostream& err, const std::string& message) {
  err << "posturelab-cli plan: " << message << "\n";
  return kExitBadInput;
}

int runPlan(const PlanOptions& options, const CommandIo& io) {
  std::ostream& out = io.out;
  std::ostream& err = io.err;
  if (options.goalTip.empty() == options.goalPosture.empty())
    return badInput(err, "give exactly one of --goal-tip X Y and --goal-posture A1 A2 ALPHA0");

  auto file = loadSceneFileArgument(options.scenePath, io.in);
  if (!file) return badInput(err, file.error());
  const Scene* scene = &file->scene;

  PlanRequest request = options.request;
  request.start = scene->path.waypoints.front();
  if (!options.goalTip.empty())
    request.goal = Eigen::Vector2d(options.goalTip[0], options.goalTip[1]);
  else
    request.goal = Posture(options.goalPosture[0], options.goalPosture[1], options.goalPosture[2]);
  // A goal at the start has nothing to plan; the planned scene would repeat its waypoint.
  if (const auto* goal = std::get_if<Posture>(&request.goal); goal && (*goal - request.start).norm() < kMinWaypointSpacing)
    return badInput(err, "--goal-posture: the goal is the start posture (the scene's first waypoint): nothing to plan");
  // --out is checked before the search: its folder must exist.
  if (!options.outPath.empty()) {
    const std::filesystem::path folder = std::filesystem::path(options.outPath).parent_path();
    std::error_code ignored;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ignored))
      return badInput(err, "--out: " + options.outPath + ": the folder " + folder.string() + " does not exist");
  }
  request.algorithm = *plannerAlgorithmFromString(options.planner);  // checked by oneOf
  seedPlannerProcess(request.seed);

  ProgressLine progress(err, "plan", progressWanted(options.progress, err));
  std::mutex progressMutex;
  request.progress = [&](double fraction) {
    const std::lock_guard<std::mutex> lock(progressMutex);
    progress.update(fraction);
  };
  const auto plan = planPosturePath(*scene, request);
  if (plan) progress.finish();
  if (!plan) {
    err << "posturelab-cli " << plan.error() << "\n";
    return kExitFailure;
  }
  nlohmann::json waypoints = nlohmann::json::array();
  for (const Posture& lambda : plan->waypoints) waypoints.push_back(vectorJson(lambda));
  nlohmann::json summary = {
      {"waypoints", waypoints},
      {"interpolation", std::string(toString(plan->interpolation))},
      {"goal_posture", vectorJson(plan->goalPosture)},
      {"min_clearance", plan->minClearance},
      {"search_states", plan->searchStates},
      {"refinements", plan->refinements},
      {"plan_seconds", plan->planSeconds},
  };
  if (!options.outPath.empty()) {
    SceneFile planned = *file;  // the input's unknown keys are written back with the plan
    planned.scene.path.waypoints = plan->waypoints;
    planned.scene.path.interpolation = plan->interpolation;
    // Whatever plan writes must validate: check the very text that would be written.
    if (auto valid = parseScene(sceneToJson(planned)); !valid) {
      err << "posturelab-cli plan: the planned scene does not validate, not written: " << valid.error() << "\n";
      return kExitFailure;
    }
    const auto saved = saveSceneFile(planned, options.outPath);
    if (!saved) return badInput(err, "--out: " + saved.error());
    summary["out"] = options.outPath;
  }
  if (auto finite = checkFiniteJson(summary); !finite) {
    err << "posturelab-cli plan: the answer is not finite (" << finite.error() << ")\n";
    return kExitFailure;
  }
  printJson(out, summary);
  return kExitOk;
}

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
