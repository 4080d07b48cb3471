// SPDX-License-Identifier: GPL-3.0-or-later
// estimatePathStability (engine/sim/path_stability.hpp): its largest ρ is the estimate at its
// own sample time, bit for bit; no sample of a finer grid that contains its times is larger at
// those times; ρ^N is the growth; a cancel between samples stops it with FailureKind::Cancelled;
// a run's path figure is this function's on the run's start problem; and the same path asked
// again gets the same figure while a changed gain or arm is computed anew.

#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/path_stability.hpp"
#include "posturelab/sim/scene_stability.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/sim/stability_estimate.hpp"

using namespace posturelab;

namespace {

/// The paper scene's start problem under `controller` (what simulate() poses), with its models.
struct StartProblem {
  Scene scene = Scene::paperDefaults();
  ArmModel model = *scene.armModel();
  ArmModel plantModel = *scene.plantArmModel();
  DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  StabilityProblem problem;
  explicit StartProblem(ControllerType controller) {
    DesiredState start(scene.links());
    trajectory.evaluate(0.0, start);
    problem = startStabilityProblem(scene, plantModel, model, *scene.controllerSettings(), controller, PlantType::Rigid,
                                    scene.simulation.dt, start);
  }
  double rhoAt(double t) const {
    DesiredState desired(scene.links());
    trajectory.evaluate(t, desired);
    StabilityProblem at = problem;
    at.posture = desired.q;
    at.velocity = desired.qd;
    at.acceleration = desired.qdd;
    return estimateStability(at)->spectralRadius;
  }
};

}  // namespace

class TestPathStability : public QObject {
  Q_OBJECT
 private slots:
  void theLargestIsTheEstimateAtItsTime() {
    const StartProblem start(ControllerType::Pd);
    const int samples = 4;
    const auto along = estimatePathStability(start.problem, start.trajectory, 1600, samples);
    QVERIFY2(along, along ? "" : along.error().c_str());
    QCOMPARE(along->samples, samples + 1);
    QCOMPARE_EQ(along->spectralRadius, start.rhoAt(along->time));
    // Every sample time j·T/m, estimated on its own, is at most the reported largest.
    const double duration = start.scene.timing.duration;
    for (int j = 0; j <= samples; ++j) QVERIFY(start.rhoAt(duration * j / samples) <= along->spectralRadius);
    QVERIFY(along->label == classifyStability(along->spectralRadius));
    QCOMPARE_EQ(along->growth, std::exp(1600 * std::log(along->spectralRadius)));
  }

  void anUnstableSampleIsTheEstimateBitForBit() {
    // The paper's feedforward loop under explicit Euler is marginal at rest and unstable
    // mid-path: the samples after the start take ρ alone (no warning, no fastest mode), which
    // must be the number estimateStability reports there.
    const StartProblem start(ControllerType::Feedforward);
    const auto along = estimatePathStability(start.problem, start.trajectory, 1600, 8);
    QVERIFY2(along, along ? "" : along.error().c_str());
    QVERIFY(along->label == StabilityLabel::Unstable);
    QVERIFY(along->time > 0.0);
    QCOMPARE_EQ(along->spectralRadius, start.rhoAt(along->time));
  }

  void moreSamplesNeverFindLess() {
    // The times of 4 samples are among those of 8: the largest over 8 is at least the largest over 4.
    const StartProblem start(ControllerType::Feedforward);
    const auto four = estimatePathStability(start.problem, start.trajectory, 1600, 4);
    const auto eight = estimatePathStability(start.problem, start.trajectory, 1600, 8);
    QVERIFY(four && eight);
    QVERIFY(eight->spectralRadius >= four->spectralRadius);
  }

  void aCancelStopsItWithItsKind() {
    StartProblem start(ControllerType::Pd);
    std::atomic<bool> cancel{true};
    start.problem.control.cancel = &cancel;
    const auto along = estimatePathStability(start.problem, start.trajectory, 1600, 8);
    QVERIFY(!along);
    QVERIFY(along.errorKind() == FailureKind::Cancelled);
  }

  void theRunsPathFigureIsThisFunctions() {
    const StartProblem start(ControllerType::Pd);
    SimulationOptions options;
    options.pathStabilitySamples = 8;
    const auto run = simulate(start.scene, ControllerType::Pd, options);
    QVERIFY(run && run->pathStability);
    const auto along = estimatePathStability(start.problem, start.trajectory, controlSteps(start.scene), 8);
    QVERIFY(along);
    QCOMPARE_EQ(run->pathStability->spectralRadius, along->spectralRadius);
    QCOMPARE_EQ(run->pathStability->time, along->time);
  }

  void theSamePathAgainIsRememberedAndAChangedOneIsNot() {
    StartProblem start(ControllerType::Feedforward);
    const int samples = 8;
    const double duration = start.scene.timing.duration;
    // The largest ρ of the samples estimated one by one, with the problem as it is now.
    const auto largestOneByOne = [&] {
      double largest = 0.0;
      for (int j = 0; j <= samples; ++j) largest = std::max(largest, start.rhoAt(duration * j / samples));
      return largest;
    };
    const auto first = estimatePathStability(start.problem, start.trajectory, 1600, samples);
    const auto again = estimatePathStability(start.problem, start.trajectory, 1600, samples);
    QVERIFY(first && again);
    QCOMPARE_EQ(first->spectralRadius, largestOneByOne());
    QCOMPARE_EQ(again->spectralRadius, first->spectralRadius);
    QCOMPARE_EQ(again->time, first->time);
    // A gain changes every sample's problem: computed again, not the remembered figure.
    start.problem.kp *= 3.0;
    const auto stiffer = estimatePathStability(start.problem, start.trajectory, 1600, samples);
    QVERIFY(stiffer);
    QVERIFY(stiffer->spectralRadius != first->spectralRadius);
    QCOMPARE_EQ(stiffer->spectralRadius, largestOneByOne());
    // So does the simulated arm changed in place (the same address, a heavier arm).
    start.plantModel = *ArmModel::uniform(start.scene.links(), start.scene.linkLengths()[0], 3.0);
    const auto heavier = estimatePathStability(start.problem, start.trajectory, 1600, samples);
    QVERIFY(heavier);
    QVERIFY(heavier->spectralRadius != stiffer->spectralRadius);
    QCOMPARE_EQ(heavier->spectralRadius, largestOneByOne());
  }

  void refusals() {
    const StartProblem start(ControllerType::Pd);
    QVERIFY(!estimatePathStability(start.problem, start.trajectory, 1600, 0));
  }
};

QTEST_APPLESS_MAIN(TestPathStability)
#include "test_path_stability.moc"
