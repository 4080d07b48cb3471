// SPDX-License-Identifier: GPL-3.0-or-later
// Dynamics benchmarks: RNEA, ABA, one complete control step, and MuJoCo's mj_step on the
// same chain, with the speed-up over MuJoCo measured in the same run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/model/arm_model.hpp"
#include "engine/dynamics/dynamics_workspace.hpp"
#include "engine/dynamics/forward_dynamics.hpp"
#include "engine/dynamics/inverse_dynamics.hpp"
#include "support/mujoco_chain.hpp"

using namespace posturelab;

namespace {

constexpr double kDt = 0.005;      // the paper's step [s]
constexpr double kKp = 4.0;        // the paper's gains
constexpr double kKv = 0.02;
constexpr int kStepsPerRun = 1600; // the paper's run: 8 s at 5 ms; the state is reset after it

ArmModel paperArm(int n) { return *ArmModel::uniform(n, 0.08, 0.3, 0.0); }

/// A smooth bent posture, its rate and acceleration: what a tracking step sees.
struct Trajectory {
  Eigen::VectorXd q, qd, qdd;
  explicit Trajectory(int n) : q(n), qd(n), qdd(n) {
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) / n;
      q[i] = 0.6 * std::sin(2.0 * M_PI * s) / n + (i == 0 ? 0.3 : 0.0);
      qd[i] = 0.2 * std::cos(2.0 * M_PI * s) / n;
      qdd[i] = 0.1 * std::sin(4.0 * M_PI * s) / n;
    }
  }
};

/// One control step as the simulation does it: τ_ff = RNEA(q_d, q̇_d, q̈_d),
/// τ = τ_ff + Kv (q̇_d − q̇) + Kp (q_d − q), q̈ = ABA(q, q̇, τ), explicit Euler.
struct ControlLoop {
  ArmModel model;
  DynamicsWorkspace ws;
  Trajectory desired;
  Eigen::VectorXd q, qd, qdd, tauFF, tau;
  int step = 0;
  explicit ControlLoop(int n)
      : model(paperArm(n)), ws(model), desired(n), q(desired.q), qd(desired.qd), qdd(n), tauFF(n),
        tau(n) {}
  void run() {
    inverseDynamics(model, ws, desired.q, desired.qd, desired.qdd, tauFF);
    tau = tauFF + kKv * (desired.qd - qd) + kKp * (desired.q - q);
    forwardDynamics(model, ws, q, qd, tau, qdd);
    q += kDt * qd;  // q_{k+1} = q_k + dt q̇_k
    qd += kDt * qdd;  // q̇_{k+1} = q̇_k + dt q̈_k
    // Restart after one paper run, or when the loop leaves its stability region (explicit
    // Euler with the paper's gains diverges for long arms): the timing stays that of sane states.
    if (++step == kStepsPerRun || !(std::abs(q[q.size() - 1]) < 10.0)) {
      step = 0;
      q = desired.q;
      qd = desired.qd;
    }
  }
};

/// MuJoCo's chain under a constant joint torque, Euler at the same step.
struct MujocoLoop {
  std::unique_ptr<testing::MujocoChain> chain;
  Trajectory start;
  int step = 0;
  explicit MujocoLoop(int n) : chain(testing::makeMujocoChain(paperArm(n), kDt, "Euler")), start(n) {
    if (!chain->model) throw std::runtime_error(chain->error);
    reset();
    for (int i = 0; i < n; ++i) chain->data->qfrc_applied[i] = 1e-3 * std::cos(i);
  }
  void reset() {
    const auto n = static_cast<std::size_t>(chain->model->nv);
    std::memcpy(chain->data->qpos, start.q.data(), sizeof(double) * n);
    std::memcpy(chain->data->qvel, start.qd.data(), sizeof(double) * n);
  }
  void run() {
    mj_step(chain->model, chain->data);
    if (++step == kStepsPerRun) {
      step = 0;
      reset();
    }
  }
};

void BM_InverseDynamics(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ArmModel model = paperArm(n);
  DynamicsWorkspace ws(model);
  const Trajectory x(n);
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
  const Trajectory x(n);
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
  ControlLoop loop(n);
  for (auto _ : state) {
    loop.run();
    benchmark::DoNotOptimize(loop.q.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_link"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_MujocoStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  MujocoLoop loop(n);
  for (auto _ : state) {
    loop.run();
    benchmark::ClobberMemory();
  }
}

/// Both loops timed in turn, in blocks of one paper run; the counter `speedup` is
/// (mj_step time) / (control step time), both per step.
void BM_SpeedupOverMujoco(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ControlLoop ours(n);
  MujocoLoop theirs(n);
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
