// SPDX-License-Identifier: GPL-3.0-or-later
// The whole run beside its step and beside MuJoCo's mj_step on the same chain, in one table
// (docs/design.md section 5: whole run ≥ 5× mj_step at n = 10, ≥ 20× at n = 80).
//
// BM_WholeRun/n runs the scene the way `posturelab-cli run SCENE --controller feedforward`
// does (posturelab::runScene: collision World, stability estimates, trace and summary), then,
// in the same iteration, one paper run of the bare control step (bench/bench_loops.hpp) and
// one of mj_step on the same ArmModel. Every counter is thread CPU time (the machine is
// shared: wall time counts other processes' turns), per control step [ns]:
//   ns_per_step          SimulationRun::simCpuSeconds / steps: the step loop that summary.json's
//                        sim_seconds times (trace, errors, collision checks included);
//   call_ns_per_step     the whole runScene call / steps (World, stability estimates, tables);
//   step_ns              the bare control step (RNEA + law + ABA + Euler), same chain;
//   mujoco_ns_per_step   mj_step, same chain;
//   speedup              mujoco_ns_per_step / ns_per_step (the target);
//   step_speedup         mujoco_ns_per_step / step_ns (what the step alone gives).
// n = 10: scenes/paper.json. n = 43: MuJoCo's long chain (the length of MuJoCo issue 2898's
// crash report), 100 and 150: chains Debian's MuJoCo cannot load from XML (the rows say so).
// n ≠ 10: the same scene with n links of 0.8/n m, 3/n kg (the same 0.8 m, 3 kg arm; 0.01 m,
// 0.0375 kg at n = 80), feedforward kp 1e-3, kv 1e-5 (kp 4 is unstable at 5 ms on the 80-link
// chain: ρ ≈ 36), explicit Euler at 5 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <exception>
#include <optional>
#include <string>

#include "bench/bench_loops.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/run/run_scene.hpp"

namespace {

using namespace posturelab;

Scene paperScene() {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  return scene ? *scene : Scene::paperDefaults();
}

/// The paper scene, or its arm refined to n links of the same total length and mass.
Scene wholeRunScene(int n) {
  Scene scene = paperScene();
  if (n == scene.links()) return scene;
  const double length = 0.8 / n;
  const double mass = 3.0 / n;
  scene.arm.definition.links.assign(static_cast<std::size_t>(n), LinkDefinition{length, mass, std::nullopt, std::nullopt, 0.0});
  scene.controller.type = ControllerType::Feedforward;
  scene.controller.kp = 1e-3;
  scene.controller.kv = 1e-5;
  return scene;
}

/// CPU time of the calling thread [s].
double cpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// A sink that drops the rows (what a streamed run costs before any text is formatted).
class DroppingSink final : public TraceSink {
 public:
  void write(const Trace& block, int firstRow) override { benchmark::DoNotOptimize(block.row(0) + firstRow); }
};

void wholeRun(benchmark::State& state, bool streamed) {
  const int n = static_cast<int>(state.range(0));
  const Scene scene = wholeRunScene(n);
  const ArmModel arm = *scene.armModel();
  const double kp = std::get<double>(scene.controller.kp);
  const double kv = std::get<double>(scene.controller.kv);
  bench::ControlLoop step(arm, kp, kv);
  // Debian's MuJoCo reads the chain from MJCF through tinyxml2, whose nesting limit a chain of
  // about 100 bodies exceeds: the row says so instead of being left out.
  std::optional<bench::MujocoLoop> mujoco;
  try {
    mujoco.emplace(arm);
  } catch (const std::exception& error) {
    std::string reason = "MuJoCo cannot load the " + std::to_string(n) + "-body chain from XML: " + error.what();
    std::replace(reason.begin(), reason.end(), '\n', ' ');  // one table row
    state.SkipWithError(reason.c_str());
    return;
  }
  const ControllerType controllers[] = {ControllerType::Feedforward};
  double loopSeconds = 0.0, callSeconds = 0.0, stepSeconds = 0.0, mujocoSeconds = 0.0;
  double steps = 0.0;
  for (auto _ : state) {
    const auto t0 = cpuSeconds();
    DroppingSink sink;
    RunSceneOptions options;
    if (streamed) options.traceSink = [&sink](std::size_t) -> TraceSink* { return &sink; };
    auto ran = runScene(scene, controllers, options);
    const auto t1 = cpuSeconds();
    if (!ran || ran->runs.empty() || ran->runs.front().outcome.status != RunStatus::Ok) {
      state.SkipWithError("the whole-run scene did not run to the end");
      return;
    }
    const SimulationRun& run = ran->runs.front();
    loopSeconds += run.simCpuSeconds;
    callSeconds += t1 - t0;
    steps += run.steps;
    const auto t2 = cpuSeconds();
    for (int k = 0; k < bench::kStepsPerRun; ++k) step.run();
    benchmark::DoNotOptimize(step.q.data());
    const auto t3 = cpuSeconds();
    for (int k = 0; k < bench::kStepsPerRun; ++k) mujoco->run();
    benchmark::ClobberMemory();
    const auto t4 = cpuSeconds();
    stepSeconds += t3 - t2;
    mujocoSeconds += t4 - t3;
  }
  const double loops = static_cast<double>(state.iterations()) * bench::kStepsPerRun;
  state.counters["ns_per_step"] = 1e9 * loopSeconds / steps;
  state.counters["call_ns_per_step"] = 1e9 * callSeconds / steps;
  state.counters["step_ns"] = 1e9 * stepSeconds / loops;
  state.counters["mujoco_ns_per_step"] = 1e9 * mujocoSeconds / loops;
  state.counters["speedup"] = (mujocoSeconds / loops) / (loopSeconds / steps);
  state.counters["step_speedup"] = mujocoSeconds / stepSeconds;
}

void BM_WholeRun(benchmark::State& state) { wholeRun(state, false); }
/// The same with the rows streamed (run --out): one 256-row block held, the sink drops it.
void BM_WholeRunStreamed(benchmark::State& state) { wholeRun(state, true); }

}  // namespace

BENCHMARK(BM_WholeRun)->Arg(10)->Arg(43)->Arg(80)->Arg(100)->Arg(150)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeRunStreamed)->Arg(10)->Arg(80)->Unit(benchmark::kMillisecond);
