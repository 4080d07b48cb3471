// SPDX-License-Identifier: GPL-3.0-or-later
// runScene (engine/run/run_scene.hpp), the pipeline posturelab-cli run and the workbench share:
// one collision World per scene, shared with the result; every controller in the order asked,
// each run identical to simulate() with a WorldCollisionMonitor of its own (what both fronts
// did before); one progress count over all controllers; cancellation; no world without
// obstacles.
#include <QtTest/QtTest>

#include <atomic>
#include <vector>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/run/run_scene.hpp"
#include "posturelab/world/world_collision_monitor.hpp"
#include "support/scene_files.hpp"

using namespace posturelab;

namespace {

Scene paperScene() { return testing::sceneFile("paper.json"); }

/// Same trace, value for value (doubles compared exactly).
bool sameTrace(const Trace& a, const Trace& b) {
  if (a.rows() != b.rows() || a.columns() != b.columns()) return false;
  for (int k = 0; k < a.rows(); ++k)
    for (int c = 0; c < a.columns(); ++c)
      if (a.value(k, c) != b.value(k, c)) return false;
  return true;
}

/// Same contacts, row by row (link, obstacle and point exactly).
bool sameContacts(const ContactLog& a, const ContactLog& b) {
  if (a.rows() != b.rows()) return false;
  for (int k = 0; k < a.rows(); ++k) {
    const auto ra = a.row(k), rb = b.row(k);
    if (ra.size() != rb.size()) return false;
    for (std::size_t p = 0; p < ra.size(); ++p)
      if (ra[p].link != rb[p].link || ra[p].obstacle != rb[p].obstacle || ra[p].point != rb[p].point) return false;
  }
  return true;
}

/// Everything a user sees of a run is the same: trace, contacts, outcome, summary, stability.
bool sameRun(const SimulationRun& a, const SimulationRun& b, QString& why) {
  why = QString::fromUtf8(toString(a.controller).data());
  if (a.controller != b.controller || a.plant != b.plant || a.steps != b.steps) return (why += ": controller/plant/steps"), false;
  if (!sameTrace(a.trace, b.trace)) return (why += ": trace"), false;
  if (!sameContacts(a.contacts, b.contacts)) return (why += ": contacts"), false;
  const RunOutcome &oa = a.outcome, &ob = b.outcome;
  if (oa.status != ob.status || oa.step != ob.step || oa.time != ob.time || oa.joint != ob.joint ||
      oa.message != ob.message || oa.hint != ob.hint || oa.collision.has_value() != ob.collision.has_value())
    return (why += ": outcome " + QString::fromStdString(oa.message) + " | " + QString::fromStdString(ob.message)), false;
  if (oa.collision && (oa.collision->link != ob.collision->link || oa.collision->obstacle != ob.collision->obstacle))
    return (why += ": collision"), false;
  const TraceSummary &sa = a.summary, &sb = b.summary;
  if (sa.maxPostureError != sb.maxPostureError || sa.rmsPostureError != sb.rmsPostureError ||
      sa.maxTipError != sb.maxTipError || sa.maxAbsTorque != sb.maxAbsTorque ||
      sa.maxContactForce != sb.maxContactForce || sa.contactTime != sb.contactTime)
    return (why += ": summary"), false;
  if (a.spectralRadius != b.spectralRadius || a.stabilityNote != b.stabilityNote) return (why += ": stability"), false;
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
    std::vector<std::pair<long long, long long>> reports;
    RunSceneOptions options;
    options.control.progress = [&reports](long long done, long long total) { reports.emplace_back(done, total); };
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

  void parallelRunsEqualSequentialRuns() {
    Scene scene = paperScene();
    scene.obstacles.push_back(Obstacle{CircleObstacle{{0.55, -0.35}, 0.06}, "in the way"});
    for (const PlantType plant : {PlantType::Rigid, PlantType::Box2d}) {
      RunSceneOptions one;
      one.threads = 1;
      one.plantType = plant;
      RunSceneOptions four = one;
      four.threads = 4;
      std::vector<std::pair<long long, long long>> reports;
      four.control.progress = [&reports](long long done, long long total) { reports.emplace_back(done, total); };
      auto sequential = runScene(scene, kFour, one);
      auto parallel = runScene(scene, kFour, four);
      QVERIFY2(sequential.ok() && parallel.ok(), "runScene failed");
      QCOMPARE(parallel->runs.size(), sequential->runs.size());
      QCOMPARE(parallel->failures.size(), sequential->failures.size());
      for (std::size_t c = 0; c < sequential->runs.size(); ++c) {
        QString why;
        QVERIFY2(sameRun(parallel->runs[c], sequential->runs[c], why), qPrintable(why));
      }
      // Progress from four threads: one count, never going back, ending at the total.
      QVERIFY(!reports.empty());
      for (std::size_t k = 1; k < reports.size(); ++k) QVERIFY(reports[k].first >= reports[k - 1].first);
      QCOMPARE(reports.back().first, reports.back().second);
    }
  }

  void cacheKeepsTheWorldForAGainEdit() {
    Scene scene = paperScene();
    RunSceneCache cache;
    RunSceneOptions options;
    options.cache = &cache;
    auto first = runScene(scene, kFour, options);
    QVERIFY2(first.ok(), first.error().c_str());
    QCOMPARE(cache.worldsBuilt(), 1);
    QCOMPARE(cache.runsSimulated(), 4);
    scene.controller.kp = 3.0;
    auto edited = runScene(scene, kFour, options);
    QVERIFY2(edited.ok(), edited.error().c_str());
    QCOMPARE(cache.worldsBuilt(), 1);         // the same obstacles and arm: the same World
    QVERIFY(edited->world == first->world);
    QCOMPARE(cache.tablesBuilt(), 1);         // the same arm, path and timing: the same table
    QCOMPARE(cache.runsSimulated(), 8);       // new gains: every controller simulated again
    QCOMPARE(cache.runsReplayed(), 0);
    auto fresh = runScene(scene, kFour);
    QVERIFY(fresh.ok());
    for (std::size_t c = 0; c < kFour.size(); ++c) {
      QString why;
      QVERIFY2(sameRun(edited->runs[c], fresh->runs[c], why), qPrintable(why));
    }
  }

  void obstacleEditReplaysTheMotion() {
    Scene scene = paperScene();
    RunSceneCache cache;
    RunSceneOptions options;
    options.cache = &cache;
    QVERIFY(runScene(scene, kFour, options).ok());
    QCOMPARE(cache.runsSimulated(), 4);
    QCOMPARE(cache.tablesBuilt(), 1);
    // Obstacles moved out of the way, into the way, renamed, removed, added: each time the
    // runs equal a run from scratch, and no controller is simulated again.
    std::vector<Scene> edits;
    Scene moved = scene;
    std::get<CircleObstacle>(moved.obstacles[0].shape).center = {0.55, -0.35};
    edits.push_back(moved);
    Scene renamed = moved;
    renamed.obstacles[0].name = "renamed";
    edits.push_back(renamed);
    Scene added = renamed;
    added.obstacles.push_back(Obstacle{CircleObstacle{{0.7, 0.2}, 0.1}, ""});
    edits.push_back(added);
    Scene none = scene;
    none.obstacles.clear();
    edits.push_back(none);
    edits.push_back(scene);
    bool anyCollision = false;
    for (std::size_t e = 0; e < edits.size(); ++e) {
      auto replayed = runScene(edits[e], kFour, options);
      auto fresh = runScene(edits[e], kFour);
      QVERIFY2(replayed.ok() && fresh.ok(), "runScene failed");
      QCOMPARE(replayed->runs.size(), fresh->runs.size());
      QCOMPARE(replayed->world == nullptr, fresh->world == nullptr);
      for (std::size_t c = 0; c < fresh->runs.size(); ++c) {
        QString why;
        QVERIFY2(sameRun(replayed->runs[c], fresh->runs[c], why), qPrintable(QString("edit %1 ").arg(e) + why));
        anyCollision = anyCollision || fresh->runs[c].outcome.status == RunStatus::Collision;
      }
    }
    QVERIFY2(anyCollision, "some edit should put an obstacle in some arm's way");
    QCOMPARE(cache.runsSimulated(), 4);
    QCOMPARE(cache.runsReplayed(), 4 * static_cast<int>(edits.size()));
    QCOMPARE(cache.tablesBuilt(), 1);  // nothing simulated: no table needed again
    // The Box2D plant feels the obstacles: there a moved obstacle is simulated again.
    RunSceneCache box2dCache;
    RunSceneOptions box2d;
    box2d.cache = &box2dCache;
    box2d.plantType = PlantType::Box2d;
    const ControllerType feedforward[] = {ControllerType::Feedforward};
    QVERIFY(runScene(scene, feedforward, box2d).ok());
    QVERIFY(runScene(moved, feedforward, box2d).ok());
    QCOMPARE(box2dCache.runsSimulated(), 2);
    QCOMPARE(box2dCache.runsReplayed(), 0);
  }

  void cancelledBeforeStartRunsNothing() {
    const Scene scene = paperScene();
    std::atomic<bool> cancel{true};
    RunSceneOptions options;
    options.control.cancel = &cancel;
    auto ran = runScene(scene, kFour, options);
    QVERIFY2(ran.ok(), ran.error().c_str());
    QVERIFY(ran->runs.empty());
    QVERIFY(ran->failures.empty());
  }
};

QTEST_MAIN(TestRunScene)
#include "test_run_scene.moc"
