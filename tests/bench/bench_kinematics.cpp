// SPDX-License-Identifier: GPL-3.0-or-later
// Kinematics costs: closed-form IK (5), q = Jλ·λ (6), joint positions, tip-exact IK.
#include <benchmark/benchmark.h>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"

namespace {

void BM_InverseKinematicsClosedForm(benchmark::State& state) {
  const Eigen::Vector2d target(0.5, 0.3);
  for (auto _ : state) {
    auto lambda = posturelab::inverseKinematics(target, 0.3, 0.8);
    benchmark::DoNotOptimize(lambda);
  }
}
BENCHMARK(BM_InverseKinematicsClosedForm);

void BM_JointAngles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const posturelab::PostureJacobian map(n, 0.8 / n);
  Eigen::VectorXd q(n);
  const posturelab::Posture lambda(0.9, -0.4, 0.3);
  for (auto _ : state) {
    map.jointAngles(lambda, q);
    benchmark::DoNotOptimize(q.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_JointAngles)->Arg(10)->Arg(100)->Arg(1000);

void BM_JointPositions(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const posturelab::PostureJacobian map(n, 0.8 / n);
  const Eigen::VectorXd q = map.jointAngles(posturelab::Posture(0.9, -0.4, 0.3));
  Eigen::Matrix2Xd joints(2, n + 1);
  for (auto _ : state) {
    posturelab::jointPositions(map.linkLengths(), q, Eigen::Vector2d::Zero(), joints);
    benchmark::DoNotOptimize(joints.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_JointPositions)->Arg(10)->Arg(100)->Arg(1000);

void BM_InverseKinematicsTipExact(benchmark::State& state) {
  const posturelab::PostureJacobian map(10, 0.08);
  const Eigen::Vector2d target(0.5, 0.3);
  for (auto _ : state) {
    auto solution = posturelab::inverseKinematicsTipExact(map, target, 0.3);
    benchmark::DoNotOptimize(solution);
  }
}
BENCHMARK(BM_InverseKinematicsTipExact);

}  // namespace
