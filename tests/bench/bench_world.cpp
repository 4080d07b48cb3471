// SPDX-License-Identifier: GPL-3.0-or-later
// The Box2D world and plant: one collision query, one clearance query, a 200 × 200 posture-space
// slice of the paper scene (docs/design.md section 5: ≤ 100 ms), one Box2D plant step.
#include <benchmark/benchmark.h>

#include "posturelab/world/box2d_plant.hpp"
#include "posturelab/planning/obstacle_map.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/world/world.hpp"

namespace {

using namespace posturelab;

Scene paperScene() {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  return scene ? *scene : Scene::paperDefaults();
}

World paperWorld() { return *World::fromScene(paperScene()); }

// A posture on the paper path (mid-way waypoint): the arm among the obstacles.
const Posture kMidPosture(0.5, 0.0, 0.6);

void BM_WorldFirstContact(benchmark::State& state) {
  const World world = paperWorld();
  const PostureJacobian map(world.linkLengths());
  WorldWorkspace ws(world);
  const Eigen::VectorXd q = map.jointAngles(kMidPosture);
  for (auto _ : state) benchmark::DoNotOptimize(world.firstObstacleContact(q, ws));
}
BENCHMARK(BM_WorldFirstContact);

void BM_WorldSummary(benchmark::State& state) {
  const World world = paperWorld();
  const PostureJacobian map(world.linkLengths());
  WorldWorkspace ws(world);
  for (auto _ : state) benchmark::DoNotOptimize(world.summarize(map, kMidPosture, ws));
}
BENCHMARK(BM_WorldSummary);

void BM_WorldFullQuery(benchmark::State& state) {
  const World world = paperWorld();
  const PostureJacobian map(world.linkLengths());
  WorldWorkspace ws(world);
  WorldReport report = world.makeReport();
  for (auto _ : state) {
    world.query(map, kMidPosture, ws, report);
    benchmark::DoNotOptimize(report.linkClearance.data());
  }
}
BENCHMARK(BM_WorldFullQuery);

void BM_PostureSlice200(benchmark::State& state) {
  const World world = paperWorld();
  const PostureJacobian map(world.linkLengths());
  PostureSliceSpec spec;
  spec.alpha0 = 0.6;
  spec.a1Count = 200;
  spec.a2Count = 200;
  PostureSliceOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(computePostureSlice(world, map, spec, options));
}
BENCHMARK(BM_PostureSlice200)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Box2dPlantStep(benchmark::State& state) {
  Scene scene = paperScene();
  scene.obstacles.clear();
  auto plant = makeBox2dPlant(scene);
  const PostureJacobian map(scene.linkLengths());
  const Eigen::VectorXd q0 = map.jointAngles(kMidPosture);
  (*plant)->reset(q0, Eigen::VectorXd::Zero(q0.size()));
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(q0.size(), 1e-3);
  int steps = 0;
  for (auto _ : state) {
    (*plant)->step(tau, 0.001);
    if (++steps == 4000) {  // keep the arm near its start posture
      state.PauseTiming();
      (*plant)->reset(q0, Eigen::VectorXd::Zero(q0.size()));
      steps = 0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_Box2dPlantStep);

}  // namespace
