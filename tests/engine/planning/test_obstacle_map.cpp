// SPDX-License-Identifier: GPL-3.0-or-later
// Posture-space obstacle maps: cells agree with direct world queries, threads do not change the
// result, cancellation stops early, and the clearance along a path.
#include <atomic>
#include <cmath>

#include <QtTest>

#include "posturelab/control/posture_path.hpp"
#include "posturelab/planning/obstacle_map.hpp"
#include "posturelab/model/scene.hpp"

using namespace posturelab;

namespace {

World worldOf(std::vector<Obstacle> obstacles, int links = 10, double length = 0.08) {
  WorldDefinition definition;
  definition.obstacles = std::move(obstacles);
  definition.linkLengths = Eigen::VectorXd::Constant(links, length);
  auto world = World::create(definition);
  if (!world) qFatal("%s", world.error().c_str());
  return *world;
}

World paperWorld() {
  auto world = World::fromScene(Scene::paperDefaults());
  if (!world) qFatal("%s", world.error().c_str());
  return *world;
}

PostureSlice slice(const World& world, const PostureSliceSpec& spec, PostureSliceOptions options = {}) {
  auto result = computePostureSlice(world, PostureJacobian(world.links(), world.linkLengths()[0]), spec, options);
  if (!result) qFatal("%s", result.error().c_str());
  return *result;
}

}  // namespace

class TestPostureSpaceMap : public QObject {
  Q_OBJECT

 private slots:
  void cellsAgreeWithDirectQueries() {
    const World world = paperWorld();
    const PostureJacobian map(10, 0.08);
    PostureSliceSpec spec;
    spec.alpha0 = 0.4;
    spec.a1Count = 31;
    spec.a2Count = 27;
    spec.a1Min = -2.5;
    spec.a1Max = 2.5;
    spec.a2Min = -2.0;
    spec.a2Max = 2.0;
    const PostureSlice s = slice(world, spec);
    QCOMPARE(s.rowsDone, spec.a2Count);
    QVERIFY(!s.cancelled);
    WorldWorkspace ws(world);
    WorldReport report = world.makeReport();
    int counts[3] = {0, 0, 0};
    for (int j = 0; j < spec.a2Count; ++j) {
      for (int i = 0; i < spec.a1Count; ++i) {
        const Posture lambda = s.postureAt(i, j);
        QCOMPARE(lambda[kAlpha0], 0.4);
        world.query(map, lambda, ws, report);
        const PostureCell expected = !report.obstacleContacts.empty() ? PostureCell::ObstacleHit
                                     : !report.selfContacts.empty()   ? PostureCell::SelfIntersecting
                                                                      : PostureCell::Free;
        QCOMPARE(s.cellAt(i, j), expected);
        QCOMPARE(s.clearanceAt(i, j), report.minClearance());
        ++counts[static_cast<int>(expected)];
      }
    }
    // the slice is not trivial: all three kinds occur
    QVERIFY(counts[0] > 0 && counts[1] > 0 && counts[2] > 0);
    // nodes include the bounds
    QCOMPARE(s.a1At(0), -2.5);
    QCOMPARE(s.a1At(spec.a1Count - 1), 2.5);
    QCOMPARE(s.a2At(spec.a2Count - 1), 2.0);
  }

  void referencePostureIsFreeInAnEmptyScene() {
    PostureSliceSpec spec;
    spec.a1Count = 21;
    spec.a2Count = 21;
    const PostureSlice s = slice(worldOf({}), spec);
    QCOMPARE(s.cellAt(10, 10), PostureCell::Free);
    QCOMPARE(s.postureAt(10, 10), Posture(0.0, 0.0, 0.0));
    QVERIFY(std::isinf(s.clearanceAt(10, 10)));
  }

  void circleOverTheStraightArmHitsTheReferencePosture() {
    PostureSliceSpec spec;
    spec.a1Count = 21;
    spec.a2Count = 21;
    const PostureSlice s = slice(worldOf({Obstacle{CircleObstacle{{0.4, 0.0}, 0.03}, "disc"}}), spec);
    QCOMPARE(s.cellAt(10, 10), PostureCell::ObstacleHit);
    QCOMPARE_EQ(s.clearanceAt(10, 10), 0.0);
    // a large posture swings the arm well away from the disc on the x axis
    QVERIFY(s.cellAt(10, 20) != PostureCell::ObstacleHit);
  }

  void threadsGiveTheSingleThreadedResult() {
    const World world = paperWorld();
    PostureSliceSpec spec;
    spec.a1Count = 60;
    spec.a2Count = 50;
    spec.alpha0 = -0.3;
    PostureSliceOptions one;
    one.threads = 1;
    const PostureSlice single = slice(world, spec, one);
    for (int threads : {2, 3, 7}) {
      PostureSliceOptions many;
      many.threads = threads;
      const PostureSlice parallel = slice(world, spec, many);
      QVERIFY(parallel.cells == single.cells);
      QVERIFY(parallel.clearance == single.clearance);
    }
  }

  void cancellationStopsEarly() {
    const World world = paperWorld();
    PostureSliceSpec spec;
    spec.a1Count = 50;
    spec.a2Count = 400;
    std::atomic<bool> cancel{false};
    std::atomic<int> calls{0};
    PostureSliceOptions options;
    options.threads = 2;
    options.control.cancel = &cancel;
    options.control.progress = [&](long long done, long long total) {
      QCOMPARE(total, 400LL);
      calls.fetch_add(1);
      if (done >= 3) cancel.store(true);
    };
    const PostureSlice s = slice(world, spec, options);
    QVERIFY(s.cancelled);
    // each thread finishes at most the row it is in when the flag goes up
    QVERIFY2(s.rowsDone >= 3 && s.rowsDone <= 3 + options.threads, qPrintable(QString::number(s.rowsDone)));
    QCOMPARE(calls.load(), s.rowsDone);
    QCOMPARE(s.cellAt(0, spec.a2Count - 1), PostureCell::NotComputed);
    QVERIFY(std::isnan(s.clearanceAt(0, spec.a2Count - 1)));
    // a flag raised before the start computes nothing
    std::atomic<bool> already{true};
    PostureSliceOptions stopped;
    stopped.control.cancel = &already;
    const PostureSlice none = slice(world, spec, stopped);
    QCOMPARE(none.rowsDone, 0);
    QVERIFY(none.cancelled);
  }

  void badSpecsAreRefused() {
    const World world = worldOf({});
    const PostureJacobian map(10, 0.08);
    PostureSliceSpec reversed;
    reversed.a1Max = -2.0;
    QVERIFY(!computePostureSlice(world, map, reversed).ok());
    PostureSliceSpec empty;
    empty.a2Count = 0;
    QVERIFY(!computePostureSlice(world, map, empty).ok());
    PostureSliceSpec nan;
    nan.alpha0 = std::nan("");
    QVERIFY(!computePostureSlice(world, map, nan).ok());
    QVERIFY(!computePostureSlice(world, PostureJacobian(5, 0.08), PostureSliceSpec{}).ok());
  }

  void clearanceAlongThePaperPath() {
    const Scene scene = Scene::paperDefaults();
    const World world = paperWorld();
    const PostureJacobian map(scene.linkLengths());
    const PosturePath path(scene.path.waypoints, scene.path.interpolation);
    auto samples = clearanceAlongPath(world, map, path, 101);
    QVERIFY(samples.ok());
    QCOMPARE(samples->size(), std::size_t{101});
    QCOMPARE_EQ(samples->front().z, 0.0);
    QCOMPARE(samples->back().z, 1.0);
    WorldWorkspace ws(world);
    double tightest = std::numeric_limits<double>::infinity();
    double tightestZ = 0;
    for (const PathClearanceSample& sample : *samples) {
      QCOMPARE(sample.posture, path.eta(sample.z));
      QCOMPARE(sample.clearance, world.summarize(map, sample.posture, ws).clearance);
      if (sample.clearance < tightest) {
        tightest = sample.clearance;
        tightestZ = sample.z;
      }
    }
    qInfo("paper path: tightest clearance %.4f m at z = %.2f; start %.4f m, end %.4f m", tightest, tightestZ,
          samples->front().clearance, samples->back().clearance);
    QVERIFY(std::isfinite(tightest));
    QVERIFY(!clearanceAlongPath(world, map, path, 1).ok());
  }
};

QTEST_APPLESS_MAIN(TestPostureSpaceMap)
#include "test_obstacle_map.moc"
