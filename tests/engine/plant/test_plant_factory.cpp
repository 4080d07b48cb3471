// SPDX-License-Identifier: GPL-3.0-or-later
// Plant factories: a run without one drives the rigid plant and refuses Box2D with a message
// that says where it is built; runScene's factory (makeScenePlant) builds both, and a run on
// the rigid plant is the same numbers whichever factory built it.

#include <QTest>

#include <cstring>
#include <string>

#include "posturelab/plant/plant_factory.hpp"
#include "posturelab/plant/rigid_plant.hpp"
#include "posturelab/run/run_scene.hpp"
#include "posturelab/run/scene_plant.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

class TestPlantFactory : public QObject {
  Q_OBJECT
 private slots:
  void withoutAFactoryOnlyTheRigidPlantIsBuilt() {
    const Scene scene = Scene::paperDefaults();
    auto rigid = makeRigidPlantOnly(scene, PlantType::Rigid);
    QVERIFY(rigid);
    QVERIFY((*rigid)->type() == PlantType::Rigid);
    QCOMPARE((*rigid)->links(), scene.links());
    auto box2d = makeRigidPlantOnly(scene, PlantType::Box2d);
    QVERIFY(!box2d);
    QVERIFY2(box2d.error().find("runScene") != std::string::npos, box2d.error().c_str());
  }

  void aBox2dRunWithoutAFactoryIsRefused() {
    Scene scene = Scene::paperDefaults();
    scene.timing.duration = 0.05;
    SimulationOptions options;
    options.plantType = PlantType::Box2d;
    const auto run = simulate(scene, ControllerType::Feedforward, options);
    QVERIFY(!run);
    QVERIFY2(run.error().find("box2d") != std::string::npos, run.error().c_str());
  }

  void theScenesFactoryBuildsEveryKind() {
    const Scene scene = Scene::paperDefaults();
    for (PlantType type : {PlantType::Rigid, PlantType::Box2d}) {
      auto plant = makeScenePlant(scene, type);
      QVERIFY2(plant, plant ? "" : plant.error().c_str());
      QVERIFY((*plant)->type() == type);
      QCOMPARE((*plant)->links(), scene.links());
    }
  }

  void theRigidRunIsTheSameWhicheverFactoryBuiltIt() {
    Scene scene = Scene::paperDefaults();
    scene.obstacles.clear();
    scene.timing.duration = 0.5;
    SimulationOptions own;
    SimulationOptions scenes;
    scenes.makePlant = makeScenePlant;
    const auto a = simulate(scene, ControllerType::Feedforward, own);
    const auto b = simulate(scene, ControllerType::Feedforward, scenes);
    const auto c = runScene(scene, ControllerType::Feedforward);
    QVERIFY(a && b && c);
    QCOMPARE(a->trace.rows(), b->trace.rows());
    QCOMPARE(a->trace.rows(), c->trace.rows());
    const std::size_t rowBytes = static_cast<std::size_t>(a->trace.columns()) * sizeof(double);
    for (int k = 0; k < a->trace.rows(); ++k) {
      QCOMPARE(std::memcmp(a->trace.row(k), b->trace.row(k), rowBytes), 0);
      QCOMPARE(std::memcmp(a->trace.row(k), c->trace.row(k), rowBytes), 0);
    }
  }
};

QTEST_APPLESS_MAIN(TestPlantFactory)
#include "test_plant_factory.moc"
