// SPDX-License-Identifier: GPL-3.0-or-later
// The planner's limits (issue 14): the time limit covers the whole plan, set-up and validity
// checks included; a goal at the start or beyond the posture bounds is refused, never planned.
#include <QtTest>

#include "posturelab/model/scene.hpp"
#include "posturelab/planning/posture_planner.hpp"

using namespace posturelab;

namespace {

/// A long arm whose every validity check is expensive (self contact over n links).
Scene longArm(int links) {
  Scene scene = Scene::paperDefaults();
  scene.arm.definition.links.assign(static_cast<std::size_t>(links),
                                    LinkDefinition{0.8 / links, 0.3, std::nullopt, std::nullopt, 0.0});
  return scene;
}

}  // namespace

class TestPlannerLimits : public QObject {
  Q_OBJECT
 private slots:
  void timeLimitCoversTheValidityChecks() {
    // A limit that has passed before the first check: the plan stops in its set-up, naming
    // the phase, instead of running the checks (the issue: 90 s at 10 000 links).
    PlanRequest request;
    request.start = Posture(0.0, 0.0, 0.0);
    request.goal = Posture(0.6, -0.3, 0.5);
    request.timeLimit = 1e-9;
    const auto plan = planPosturePath(longArm(10000), request);
    QVERIFY(!plan.ok());
    QVERIFY2(QString::fromStdString(plan.error()).startsWith("plan: stopped at the time limit of 1e-09 s while "),
             plan.error().c_str());
  }

  void goalAtTheStartIsRefused() {
    PlanRequest request;
    request.start = Posture(0.0, 0.0, 0.0);
    request.goal = Posture(0.0, 0.0, 0.0);
    const auto plan = planPosturePath(Scene::paperDefaults(), request);
    QVERIFY(!plan.ok());
    QVERIFY2(QString::fromStdString(plan.error()).contains("is the start posture"), plan.error().c_str());
  }

  void goalBeyondThePostureBoundsIsRefused() {
    PlanRequest request;
    request.start = Posture(0.0, 0.0, 0.0);
    request.goal = Posture(1e300, 0.0, 0.0);
    const auto plan = planPosturePath(Scene::paperDefaults(), request);
    QVERIFY(!plan.ok());
    QCOMPARE(QString::fromStdString(plan.error()),
             QString("plan: goal posture a1: must be between -1000 and 1000 rad (got 1e+300)"));
  }
};

QTEST_APPLESS_MAIN(TestPlannerLimits)
#include "test_planner_limits.moc"
