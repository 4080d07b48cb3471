// SPDX-License-Identifier: GPL-3.0-or-later
// A scene run for one controller through runScene, among its obstacles (as posturelab-cli run does it), and the scene's stability
// estimate without a run, equal to the run's own.
#include <QtTest>

#include "posturelab/run/run_scene.hpp"
#include "posturelab/run/scene_plant.hpp"
#include "posturelab/sim/scene_stability.hpp"
#include "posturelab/world/world_collision_monitor.hpp"

using namespace posturelab;

namespace {

constexpr ControllerType kControllers[] = {ControllerType::OpenLoop, ControllerType::Pd,
                                           ControllerType::Feedforward, ControllerType::ComputedTorque};

}  // namespace

class TestSceneRun : public QObject {
  Q_OBJECT
 private slots:
  void obstaclesAreWatchedAsTheCliDoes() {
    const Scene scene = Scene::paperDefaults();
    auto monitor = WorldCollisionMonitor::fromScene(scene);
    QVERIFY(monitor);
    SimulationOptions options;
    options.collisions = &monitor.value();
    for (ControllerType controller : kControllers) {
      const auto expected = simulate(scene, controller, options);
      const auto run = runScene(scene, controller);
      QVERIFY(expected && run);
      QVERIFY(run->outcome.status == expected->outcome.status);
      QCOMPARE(run->trace.rows(), expected->trace.rows());
      for (int k = 0; k < run->trace.rows(); ++k)
        QCOMPARE(run->trace.value(k, run->trace.collisionColumn()),
                 expected->trace.value(k, expected->trace.collisionColumn()));
    }
    // PD control leaves the path far enough to touch the overhead disc of the paper scene.
    QVERIFY(runScene(scene, ControllerType::Pd)->outcome.status == RunStatus::Collision);
  }

  void stabilityEqualsTheRunsEstimate_data() {
    QTest::addColumn<int>("integrator");
    QTest::addColumn<bool>("box2d");
    for (IntegratorType integrator : {IntegratorType::Euler, IntegratorType::SemiImplicitEuler, IntegratorType::Rk4})
      for (bool box2d : {false, true})
        QTest::addRow("%s %s", std::string(toString(integrator)).c_str(), box2d ? "box2d" : "rigid")
            << static_cast<int>(integrator) << box2d;
  }
  void stabilityEqualsTheRunsEstimate() {
    QFETCH(int, integrator);
    QFETCH(bool, box2d);
    Scene scene = Scene::paperDefaults();
    scene.simulation.integrator = static_cast<IntegratorType>(integrator);
    scene.timing.duration = 0.05;
    scene.plantModel.massScale = 1.3;
    SimulationOptions options;
    if (box2d) options.plantType = PlantType::Box2d;
    options.makePlant = makeScenePlant;
    for (ControllerType controller : kControllers) {
      const auto run = simulate(scene, controller, options);
      QVERIFY2(run, run ? "" : run.error().c_str());
      const auto estimate = estimateSceneStability(scene, controller, options.plantType);
      QVERIFY(estimate);
      QVERIFY(run->spectralRadius);
      QCOMPARE(estimate->spectralRadius, *run->spectralRadius);
      QVERIFY(estimate->label == run->stabilityLabel);
    }
  }

  void bigArmsHaveNoEstimate() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links.resize(kMaxStabilityEstimateLinks + 1);
    scene.obstacles.clear();
    QVERIFY(!estimateSceneStability(scene, ControllerType::Pd));
  }
};

QTEST_APPLESS_MAIN(TestSceneRun)
#include "test_scene_run.moc"
