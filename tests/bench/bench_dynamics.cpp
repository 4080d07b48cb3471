// SPDX-License-Identifier: GPL-3.0-or-later
// Dynamics benchmarks: RNEA, ABA, one complete control step, and MuJoCo's mj_step on the
// same chain, with the speed-up over MuJoCo measured in the same run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/forward_dynamics.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "bench/bench_loops.hpp"

using namespace posturelab;

namespace {

using bench::BentPosture;
using bench::ControlLoop;
using bench::MujocoLoop;
using bench::kStepsPerRun;
using bench::paperArm;

void BM_InverseDynamics(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ArmModel model = paperArm(n);
  DynamicsWorkspace ws(model);
  const BentPosture x(n);
  Eigen::VectorXd tau(n);
  for (auto _ : state) {
    inverseDynamics(model, ws, x.q, x.qd, x.qdd, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_link"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ForwardDynamics(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ArmModel model = paperArm(n);
  DynamicsWorkspace ws(model);
  const BentPosture x(n);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(n, 1e-3), qdd(n);
  for (auto _ : state) {
    forwardDynamics(model, ws, x.q, x.qd, tau, qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_link"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ControlStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ControlLoop loop(paperArm(n));
  for (auto _ : state) {
    loop.run();
    benchmark::DoNotOptimize(loop.q.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_link"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_MujocoStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  MujocoLoop loop(paperArm(n));
  for (auto _ : state) {
    loop.run();
    benchmark::ClobberMemory();
  }
}

/// Both loops timed in turn, in blocks of one paper run; the counter `speedup` is
/// (mj_step time) / (control step time), both per step.
void BM_SpeedupOverMujoco(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ControlLoop ours(paperArm(n));
  MujocoLoop theirs(paperArm(n));
  using Clock = std::chrono::steady_clock;
  double oursSeconds = 0.0, theirsSeconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int k = 0; k < kStepsPerRun; ++k) ours.run();
    benchmark::DoNotOptimize(ours.q.data());
    const auto t1 = Clock::now();
    for (int k = 0; k < kStepsPerRun; ++k) theirs.run();
    benchmark::ClobberMemory();
    const auto t2 = Clock::now();
    oursSeconds += std::chrono::duration<double>(t1 - t0).count();
    theirsSeconds += std::chrono::duration<double>(t2 - t1).count();
  }
  const double steps = static_cast<double>(state.iterations()) * kStepsPerRun;
  state.counters["posturelab_ns"] = 1e9 * oursSeconds / steps;
  state.counters["mujoco_ns"] = 1e9 * theirsSeconds / steps;
  state.counters["speedup"] = theirsSeconds / oursSeconds;
}

}  // namespace

BENCHMARK(BM_InverseDynamics)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_ForwardDynamics)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_ControlStep)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_MujocoStep)->Arg(10)->Arg(40)->Arg(80);
BENCHMARK(BM_SpeedupOverMujoco)->Arg(10)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);
