// SPDX-License-Identifier: GPL-3.0-or-later
// The paper scene end to end (1600 control steps, rigid plant): docs/design.md section 5 asks for
// ≤ 0.6 ms for feedforward. The time reported is simulate() as a whole; the counter
// "loop_ms" is the step loop alone (SimulationRun::simSeconds, wall time), "loop_cpu_ms" the
// same loop in thread CPU time (SimulationRun::simCpuSeconds: steadier on a shared machine).
#include <benchmark/benchmark.h>

#include <string>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/simulation.hpp"

namespace {

using namespace posturelab;

Scene benchScene() {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  return scene ? *scene : Scene::paperDefaults();
}

void runScene(benchmark::State& state, ControllerType controller, bool table) {
  const Scene scene = benchScene();
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  const FeedforwardTable offline(*scene.armModel(), trajectory, scene.simulation.dt, controlSteps(scene));
  SimulationOptions options;
  if (table) options.feedforwardTable = &offline;
  double loop = 0.0, loopCpu = 0.0;
  for (auto _ : state) {
    auto run = simulate(scene, controller, options);
    benchmark::DoNotOptimize(run);
    loop += run->simSeconds;
    loopCpu += run->simCpuSeconds;
  }
  state.counters["loop_ms"] = benchmark::Counter(loop * 1e3 / static_cast<double>(state.iterations()));
  state.counters["loop_cpu_ms"] = benchmark::Counter(loopCpu * 1e3 / static_cast<double>(state.iterations()));
  state.counters["steps"] = controlSteps(scene);
}

void BM_PaperScene_Feedforward(benchmark::State& state) { runScene(state, ControllerType::Feedforward, false); }
void BM_PaperScene_FeedforwardTable(benchmark::State& state) { runScene(state, ControllerType::Feedforward, true); }
void BM_PaperScene_Pd(benchmark::State& state) { runScene(state, ControllerType::Pd, false); }
void BM_PaperScene_ComputedTorque(benchmark::State& state) { runScene(state, ControllerType::ComputedTorque, false); }

void BM_FeedforwardTableBuild(benchmark::State& state) {
  const Scene scene = benchScene();
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  const ArmModel model = *scene.armModel();
  for (auto _ : state) {
    FeedforwardTable table(model, trajectory, scene.simulation.dt, controlSteps(scene));
    benchmark::DoNotOptimize(table);
  }
}

}  // namespace

BENCHMARK(BM_PaperScene_Feedforward)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScene_FeedforwardTable)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScene_Pd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScene_ComputedTorque)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedforwardTableBuild)->Unit(benchmark::kMillisecond);
