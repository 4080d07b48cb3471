// SPDX-License-Identifier: GPL-3.0-or-later
// runScene (engine/sim/run_scene.hpp), the pipeline posturelab-cli run and the workbench share:
// one collision World per scene, shared with the result; every controller in the order asked,
// each run identical to simulate() with a WorldCollisionMonitor of its own (what both fronts
// did before); one progress count over all controllers; cancellation; no world without
// obstacles.
#include <QtTest/QtTest>

#include <atomic>
#include <vector>

#include "engine/io/scene_json.hpp"
#include "engine/sim/run_scene.hpp"
#include "engine/world/world_collision_monitor.hpp"

using namespace posturelab;

namespace {

Scene paperScene() {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  if (!scene) qFatal("scenes/paper.json: %s", scene.error().c_str());
  return *scene;
}

/// Same trace, value for value (doubles compared exactly).
bool sameTrace(const Trace& a, const Trace& b) {
  if (a.rows() != b.rows() || a.columns() != b.columns()) return false;
  for (int k = 0; k < a.rows(); ++k)
    for (int c = 0; c < a.columns(); ++c)
      if (a.value(k, c) != b.value(k, c)) return false;
  return true;
}

const std::vector<ControllerType> kFour{ControllerType::OpenLoop, ControllerType::Pd,
                                        ControllerType::Feedforward, ControllerType::ComputedTorque};

}  // namespace

class TestRunScene : public QObject {
  Q_OBJECT

 private slots:
  void runsEachControllerInOrderWithOneSharedWorld() {
    Scene scene = paperScene();
    // An obstacle in the arm's way, so that the collision column is exercised.
    scene.obstacles.push_back(Obstacle{CircleObstacle{{0.55, -0.35}, 0.06}, "in the way"});
    auto ran = runScene(scene, kFour);
    QVERIFY2(ran.ok(), ran.error().c_str());
    QVERIFY(ran->failures.empty());
    QCOMPARE(ran->runs.size(), kFour.size());
    QVERIFY(ran->world != nullptr);
    QCOMPARE(ran->world->obstacles(), static_cast<int>(scene.obstacles.size()));
    bool anyCollision = false;
    for (std::size_t c = 0; c < kFour.size(); ++c) {
      const SimulationRun& got = ran->runs[c];
      QVERIFY(got.controller == kFour[c]);
      auto monitor = WorldCollisionMonitor::fromScene(scene);
      QVERIFY2(monitor.ok(), monitor.error().c_str());
      SimulationOptions options;
      options.collisions = &*monitor;
      auto expected = simulate(scene, kFour[c], options);
      QVERIFY2(expected.ok(), expected.error().c_str());
      QVERIFY2(sameTrace(got.trace, expected->trace), toString(kFour[c]).data());
      QVERIFY(got.outcome.status == expected->outcome.status);
      QCOMPARE(got.outcome.message, expected->outcome.message);
      anyCollision = anyCollision || got.outcome.status == RunStatus::Collision;
    }
    QVERIFY2(anyCollision, "the obstacle in the way should stop some controller's arm");
  }

  void noObstaclesNoWorld() {
    Scene scene = paperScene();
    scene.obstacles.clear();
    const std::vector<ControllerType> one{ControllerType::Feedforward};
    auto ran = runScene(scene, one);
    QVERIFY2(ran.ok(), ran.error().c_str());
    QVERIFY(ran->world == nullptr);
    QCOMPARE(ran->runs.size(), std::size_t{1});
    QVERIFY(ran->runs[0].outcome.status == RunStatus::Ok);
  }

  void progressCountsOverAllControllers() {
    const Scene scene = paperScene();
    std::vector<std::pair<int, int>> reports;
    RunSceneOptions options;
    options.progress = [&reports](int done, int total) { reports.emplace_back(done, total); };
    const std::vector<ControllerType> two{ControllerType::Feedforward, ControllerType::Pd};
    auto ran = runScene(scene, two, options);
    QVERIFY2(ran.ok(), ran.error().c_str());
    QVERIFY(!reports.empty());
    const int total = 2 * controlSteps(scene);
    for (std::size_t k = 0; k < reports.size(); ++k) {
      QCOMPARE(reports[k].second, total);
      if (k > 0) QVERIFY(reports[k].first >= reports[k - 1].first);
    }
    QCOMPARE(reports.back().first, total);
  }

  void cancelledBeforeStartRunsNothing() {
    const Scene scene = paperScene();
    std::atomic<bool> cancel{true};
    RunSceneOptions options;
    options.cancel = &cancel;
    auto ran = runScene(scene, kFour, options);
    QVERIFY2(ran.ok(), ran.error().c_str());
    QVERIFY(ran->runs.empty());
    QVERIFY(ran->failures.empty());
  }
};

QTEST_MAIN(TestRunScene)
#include "test_run_scene.moc"
