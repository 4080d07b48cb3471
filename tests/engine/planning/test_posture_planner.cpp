// SPDX-License-Identifier: GPL-3.0-or-later
// The posture-space planner: collision-free splines around the example scenes' obstacles,
// tip goals through the arm's redundancy, refusals, and seeded reproducibility.
#include <QtTest>

#include <atomic>
#include <string>
#include <vector>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/planning/posture_planner.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/world/world.hpp"
#include "support/path_checks.hpp"
#include "support/planning_scenes.hpp"
#include "support/scene_files.hpp"

using namespace posturelab;

namespace {

/// Samples checked along a planned spline: far denser than the planner's own check step.
constexpr int kDenseSamples = 20000;
/// The discrete tip of a tip-goal plan lands on the target to this fraction of the arm length.
constexpr double kTipTolerance = 1e-9;

/// Number of densely sampled postures of the planned path that touch an obstacle or themselves.
int collisionsAlong(const Scene& scene, const PlanResult& plan) {
  return testing::collisionsAlong(scene, PosturePath(plan.waypoints, plan.interpolation), kDenseSamples);
}

using testing::blockedPaperScene;
using testing::tipOf;

}  // namespace

class TestPosturePlanner : public QObject {
  Q_OBJECT
 private slots:
  void plansEveryExampleSceneToItsLastWaypoint_data() {
    QTest::addColumn<QString>("file");
    for (const char* file : {"paper.json", "tight-passage.json", "snake-30.json", "gravity-computed-torque.json"})
      QTest::newRow(file) << file;
  }
  void plansEveryExampleSceneToItsLastWaypoint() {
    QFETCH(QString, file);
    const Scene scene = testing::sceneFile(file.toStdString());
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    request.goal = scene.path.waypoints.back();
    request.seed = 7;
    const auto plan = planPosturePath(scene, request);
    QVERIFY2(plan.ok(), plan.error().c_str());
    QVERIFY(plan->waypoints.size() >= 2);
    QCOMPARE(plan->waypoints.front(), request.start);
    QVERIFY((plan->waypoints.back() - scene.path.waypoints.back()).norm() < 1e-12);
    QCOMPARE(collisionsAlong(scene, *plan), 0);
    qInfo("%s: %zu waypoints, %d search states, %d refinements, min clearance %.4g m, %.3g ms",
          qPrintable(file), plan->waypoints.size(), plan->searchStates, plan->refinements,
          plan->minClearance, 1e3 * plan->planSeconds);
  }

  void aroundAnObstacleAcrossTheDirectRoute() {
    const Scene scene = blockedPaperScene();
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    request.goal = scene.path.waypoints.back();
    const auto plan = planPosturePath(scene, request);
    QVERIFY2(plan.ok(), plan.error().c_str());
    QVERIFY(plan->searchStates > 2);
    QCOMPARE(collisionsAlong(scene, *plan), 0);
  }

  void tipGoalUsesTheRedundancy() {
    const Scene scene = testing::sceneFile("paper.json");
    const Eigen::Vector2d target = tipOf(scene, scene.path.waypoints.back());
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    request.goal = target;
    request.seed = 3;
    const auto plan = planPosturePath(scene, request);
    QVERIFY2(plan.ok(), plan.error().c_str());
    QVERIFY(plan->validGoalPostures > 10);
    const double ell = scene.linkLengths().sum();
    QVERIFY((tipOf(scene, plan->waypoints.back()) - target).norm() < kTipTolerance * ell);
    QCOMPARE(collisionsAlong(scene, *plan), 0);
  }

  void goalInsideAnObstacleIsRefused() {
    const Scene scene = testing::sceneFile("paper.json");
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    const auto* box = std::get_if<BoxObstacle>(&scene.obstacles[1].shape);
    QVERIFY(box != nullptr);
    request.goal = Eigen::Vector2d(box->center);
    const auto plan = planPosturePath(scene, request);
    QVERIFY(!plan.ok());
    QVERIFY2(plan.error().find("inside obstacle 2") != std::string::npos, plan.error().c_str());
  }

  void collidingGoalPostureAndUnreachableTipAreRefused() {
    const Scene scene = testing::sceneFile("paper.json");
    const PostureJacobian map(scene.linkLengths());
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    // Swing the straight arm onto the wall (box 2, centred at x ≈ 0.53 m below the x axis).
    request.goal = Posture(0.0, 0.0, -0.36);
    auto plan = planPosturePath(scene, request);
    QVERIFY(!plan.ok());
    QVERIFY2(plan.error().find("goal posture") != std::string::npos, plan.error().c_str());
    request.goal = Eigen::Vector2d(5.0, 0.0);
    plan = planPosturePath(scene, request);
    QVERIFY(!plan.ok());
    QVERIFY2(plan.error().find("goal tip") != std::string::npos, plan.error().c_str());
  }

  void seededPlansAreReproducible() {
    Scene scene = testing::sceneFile("tight-passage.json");
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    request.goal = scene.path.waypoints.back();
    request.seed = 42;
    const auto first = planPosturePath(scene, request);
    const auto second = planPosturePath(scene, request);
    QVERIFY2(first.ok(), first.error().c_str());
    QVERIFY2(second.ok(), second.error().c_str());
    QCOMPARE(first->waypoints.size(), second->waypoints.size());
    for (std::size_t k = 0; k < first->waypoints.size(); ++k)
      QCOMPARE(first->waypoints[k], second->waypoints[k]);
  }

  void cancellationStops() {
    const Scene scene = blockedPaperScene();
    std::atomic<bool> cancel{true};
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    request.goal = scene.path.waypoints.back();
    request.control.cancel = &cancel;
    const auto plan = planPosturePath(scene, request);
    QVERIFY(!plan.ok());
    QVERIFY2(plan.error().find("cancelled") != std::string::npos, plan.error().c_str());
  }

  void cancellationStopsAPlanInProgress() {
    // The flag raised from inside the plan, at each of its progress reports in turn (set up,
    // goals found, searched, shortened, …): the plan stops there with "cancelled", never with
    // a path, and reports nothing after the report that raised it.
    const Scene scene = blockedPaperScene();
    PlanRequest request;
    request.start = scene.path.waypoints.front();
    request.goal = scene.path.waypoints.back();
    request.seed = 7;
    std::vector<double> fractions;
    request.control.progress = [&fractions](long long done, long long total) { fractions.push_back(double(done) / double(total)); };
    const auto whole = planPosturePath(scene, request);
    QVERIFY2(whole.ok(), whole.error().c_str());
    QVERIFY(fractions.size() >= 3);
    for (std::size_t at = 0; at + 1 < fractions.size(); ++at) {
      std::atomic<bool> cancel{false};
      std::size_t reports = 0;
      request.control.cancel = &cancel;
      request.control.progress = [&cancel, &reports, at](long long, long long) {
        if (reports++ == at) cancel.store(true);
      };
      const auto plan = planPosturePath(scene, request);
      const QByteArray where = QByteArray::number(fractions[at]);
      QVERIFY2(!plan.ok(), where.constData());
      QVERIFY2(plan.error().find("cancelled") != std::string::npos, (where + ": " + plan.error().c_str()).constData());
      QVERIFY2(reports == at + 1, (where + ": " + QByteArray::number(qulonglong(reports))).constData());
    }
  }
};

QTEST_APPLESS_MAIN(TestPosturePlanner)
#include "test_posture_planner.moc"
