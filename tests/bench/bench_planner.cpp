// SPDX-License-Identifier: GPL-3.0-or-later
// Planning time of the posture planner on the example scenes (target: ≤ 50 ms median for the
// paper scene). Each case plans from the scene's first waypoint; the median over repetitions
// is what Google Benchmark's *_median row reports.
#include <benchmark/benchmark.h>

#include <string>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/planning/posture_planner.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/io/scene_json.hpp"

namespace {

using namespace posturelab;

Scene exampleScene(const char* file) {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/" + file);
  if (!scene) throw std::runtime_error(scene.error());
  return *scene;
}

void planAndCount(benchmark::State& state, const Scene& scene, const PlanRequest& base) {
  std::uint64_t seed = 1;
  std::size_t waypoints = 0;
  for (auto _ : state) {
    PlanRequest request = base;
    request.seed = seed++;
    const auto plan = planPosturePath(scene, request);
    if (!plan) {
      state.SkipWithError(plan.error().c_str());
      return;
    }
    waypoints = plan->waypoints.size();
    benchmark::DoNotOptimize(waypoints);
  }
  state.counters["waypoints"] = static_cast<double>(waypoints);
}

/// To the scene's last waypoint, as a posture goal.
void BM_PlanToLastWaypoint(benchmark::State& state, const char* file) {
  const Scene scene = exampleScene(file);
  PlanRequest request;
  request.start = scene.path.waypoints.front();
  request.goal = scene.path.waypoints.back();
  planAndCount(state, scene, request);
}

/// To the tip of the scene's last waypoint: the goal is the whole redundant α0 family.
void BM_PlanToTip(benchmark::State& state, const char* file) {
  const Scene scene = exampleScene(file);
  const PostureJacobian map(scene.linkLengths());
  PlanRequest request;
  request.start = scene.path.waypoints.front();
  request.goal = Eigen::Vector2d(
      tipPosition(scene.linkLengths(), map.jointAngles(scene.path.waypoints.back()), scene.arm.base));
  planAndCount(state, scene, request);
}

}  // namespace

BENCHMARK_CAPTURE(BM_PlanToLastWaypoint, paper, "paper.json")
    ->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_PlanToTip, paper, "paper.json")
    ->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_PlanToLastWaypoint, tight_passage, "tight-passage.json")
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_PlanToLastWaypoint, snake_30, "snake-30.json")
    ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
