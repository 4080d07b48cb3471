// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli plan: a collision-free posture path into a scene's waypoints.
#include <ostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli.hpp"
#include "app/cli/json_output.hpp"
#include "engine/planning/posture_planner.hpp"
#include "engine/model/scene.hpp"
#include "engine/io/scene_json.hpp"

namespace posturelab::cli {
namespace {

int badInput(std::ostream& err, const std::string& message) {
  err << "posturelab-cli plan: " << message << "\n";
  return kExitBadInput;
}

}  // namespace

int commandPlan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const auto parsed = Arguments::parse(args, {{"--goal-tip", 2},
                                              {"--goal-posture", 3},
                                              {"--seed", 1},
                                              {"--time-limit", 1},
                                              {"--planner", 1},
                                              {"--margin", 1},
                                              {"--out", 1}});
  if (!parsed) return badInput(err, parsed.error());
  if (parsed->positional().size() != 1) return badInput(err, "needs exactly one SCENE file");
  if (parsed->has("--goal-tip") == parsed->has("--goal-posture"))
    return badInput(err, "give exactly one of --goal-tip X Y and --goal-posture A1 A2 ALPHA0");

  auto scene = loadSceneFile(parsed->positional().front());
  if (!scene) return badInput(err, scene.error());

  PlanRequest request;
  request.start = scene->path.waypoints.front();
  if (parsed->has("--goal-tip")) {
    const auto x = parsed->number("--goal-tip", 0);
    const auto y = parsed->number("--goal-tip", 1);
    if (!x || !y) return badInput(err, !x ? x.error() : y.error());
    request.goal = Eigen::Vector2d(*x, *y);
  } else {
    Posture goal;
    for (int i = 0; i < 3; ++i) {
      const auto value = parsed->number("--goal-posture", static_cast<std::size_t>(i));
      if (!value) return badInput(err, value.error());
      goal[i] = *value;
    }
    request.goal = goal;
  }
  if (parsed->has("--seed")) {
    const auto seed = parsed->integer("--seed", 0, 4294967295LL);
    if (!seed) return badInput(err, seed.error());
    request.seed = static_cast<std::uint64_t>(*seed);
  }
  if (parsed->has("--time-limit")) {
    const auto limit = parsed->number("--time-limit");
    if (!limit || *limit <= 0.0) return badInput(err, limit ? "--time-limit: must be > 0" : limit.error());
    request.timeLimit = *limit;
  }
  if (parsed->has("--margin")) {
    const auto margin = parsed->number("--margin");
    if (!margin || *margin < 0.0) return badInput(err, margin ? "--margin: must be ≥ 0" : margin.error());
    request.clearanceMargin = *margin;
  }
  if (parsed->has("--planner")) {
    const auto algorithm = plannerAlgorithmFromString(parsed->values("--planner").front());
    if (!algorithm)
      return badInput(err, "--planner: unknown planner '" + parsed->values("--planner").front() +
                               "' (accepted: rrt-connect, rrt, rrt-star, prm, kpiece)");
    request.algorithm = *algorithm;
  }
  seedPlannerProcess(request.seed);

  const auto plan = planPosturePath(*scene, request);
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
  if (parsed->has("--out")) {
    Scene planned = *scene;
    planned.path.waypoints = plan->waypoints;
    planned.path.interpolation = plan->interpolation;
    const std::string& path = parsed->values("--out").front();
    const auto saved = saveSceneFile(planned, path);
    if (!saved) {
      err << "posturelab-cli plan: " << saved.error() << "\n";
      return kExitFailure;
    }
    summary["out"] = path;
  }
  printJson(out, summary);
  return kExitOk;
}

}  // namespace posturelab::cli
