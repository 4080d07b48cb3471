// SPDX-License-Identifier: GPL-3.0-or-later
// What the stability estimate costs around the paper run (engine/sim/stability_estimate.hpp):
// one point (the 4n-step Jacobian and its eigenvalues, computed afresh), the path's 1 + 8
// points as simulate() takes them after its start estimate, and the paper run with and
// without the path samples (SimulationOptions::pathStabilitySamples = 0), all thread CPU time.
#include <benchmark/benchmark.h>

#include <string>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/path_stability.hpp"
#include "posturelab/sim/simulation.hpp"

namespace {

using namespace posturelab;

Scene paper() {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  return scene ? *scene : Scene::paperDefaults();
}

/// The start problem simulate() poses for the paper scene.
StabilityProblem startProblem(const Scene& scene, const ArmModel& model, const DesiredTrajectory& trajectory) {
  DesiredState desired(scene.links());
  trajectory.evaluate(0.0, desired);
  const auto gains = scene.controllerSettings();
  StabilityProblem p;
  p.plant = &model;
  p.controller = &model;
  p.posture = desired.q;
  p.velocity = desired.qd;
  p.acceleration = desired.qdd;
  p.type = scene.controller.type;
  p.kp = gains->kp;
  p.kv = gains->kv;
  p.dt = scene.simulation.dt;
  p.integrator = scene.simulation.integrator;
  p.substeps = scene.simulation.substeps;
  return p;
}

void BM_StabilityOnePoint(benchmark::State& state) {
  const Scene scene = paper();
  const ArmModel model = *scene.armModel();
  const StabilityProblem p = startProblem(scene, model, makeDesiredTrajectory(scene));
  for (auto _ : state) benchmark::DoNotOptimize(spectralRadius(stepJacobian(p)));
}

void BM_StabilityAlongPath(benchmark::State& state) {
  const Scene scene = paper();
  const ArmModel model = *scene.armModel();
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  const StabilityProblem p = startProblem(scene, model, trajectory);
  for (auto _ : state) {
    state.PauseTiming();
    benchmark::DoNotOptimize(estimateStability(p));  // simulate()'s start estimate, before
    state.ResumeTiming();
    benchmark::DoNotOptimize(estimatePathStability(p, trajectory, controlSteps(scene)));
  }
}

void BM_PaperRunPathSamples(benchmark::State& state) {
  const Scene scene = paper();
  SimulationOptions options;
  options.pathStabilitySamples = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(simulate(scene, scene.controller.type, options));
}

}  // namespace

BENCHMARK(BM_StabilityOnePoint)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StabilityAlongPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperRunPathSamples)->Arg(0)->Arg(kPathStabilitySamples)->Unit(benchmark::kMicrosecond);
