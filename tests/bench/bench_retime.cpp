// SPDX-License-Identifier: GPL-3.0-or-later
// The time-optimal retiming of the paper scene (engine/control/time_optimal_scaling.hpp) with
// 0.3 N·m motors at f = 0.8, on N = 100, 1000 (the default; target ≤ 2 ms) and 10000 grid
// intervals: the a, b, c coefficients (3 RNEA per grid point), both passes and the table.
#include <benchmark/benchmark.h>

#include <string>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/scene_timing.hpp"

namespace {

using namespace posturelab;

void BM_RetimePaper(benchmark::State& state) {
  auto loaded = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  Scene scene = loaded ? *loaded : Scene::paperDefaults();
  scene.arm.torqueLimit = 0.3;
  scene.timing.torqueFraction = 0.8;
  const int grid = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(retimeScene(scene, grid));
}

}  // namespace

BENCHMARK(BM_RetimePaper)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
