// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli plan: the search for a collision-free posture path into a scene's waypoints.
#include "app/cli/plan_search.hpp"

#include <filesystem>
#include <mutex>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/json_output.hpp"
#include "app/cli/progress_line.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::cli {
namespace {

int badInput(std::ostream& err, const std::string& message) {
  err << "posturelab-cli plan: " << message << "\n";
  return kExitBadInput;
}

}  // namespace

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
  request.control.progress = [&](long long done, long long total) {
    const std::lock_guard<std::mutex> lock(progressMutex);
    progress.update(done, total);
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

}  // namespace posturelab::cli
