// SPDX-License-Identifier: GPL-3.0-or-later
// estimateStability remembers its last answer per thread: the same problem gets the same
// number as computing it afresh, and a problem that differs in what ρ depends on — a model
// changed in place (same address), a gain — is computed again.
#include <QtTest/QtTest>

#include "posturelab/sim/stability_estimate.hpp"

using namespace posturelab;

namespace {

StabilityProblem rk4Problem(const ArmModel& model) {
  StabilityProblem p;
  p.plant = &model;
  p.controller = &model;
  p.posture = Eigen::VectorXd::LinSpaced(model.links(), 0.1, 0.4);
  p.type = ControllerType::Feedforward;
  p.kp = Eigen::VectorXd::Constant(model.links(), 4.0);
  p.kv = Eigen::VectorXd::Constant(model.links(), 0.02);
  p.dt = 0.005;
  p.integrator = IntegratorType::Rk4;
  return p;
}

/// ρ computed afresh, without estimateStability.
double afresh(const StabilityProblem& p) { return spectralRadius(stepJacobian(p)); }

}  // namespace

class TestStabilityRemembered : public QObject {
  Q_OBJECT
 private slots:
  void sameProblemSameNumber() {
    const ArmModel model = *ArmModel::uniform(10, 0.08, 0.3);
    const StabilityProblem p = rk4Problem(model);
    const auto first = estimateStability(p);
    const auto again = estimateStability(p);
    QVERIFY(first && again);
    QCOMPARE(again->spectralRadius, first->spectralRadius);
    QCOMPARE(first->spectralRadius, afresh(p));
    QVERIFY(again->label == first->label);
    QVERIFY(again->warning == first->warning);
  }

  void modelChangedInPlaceIsComputedAgain() {
    ArmModel model = *ArmModel::uniform(10, 0.08, 0.3);
    const StabilityProblem p = rk4Problem(model);
    const auto light = estimateStability(p);
    QVERIFY(light);
    model = *ArmModel::uniform(10, 0.08, 0.003);  // the same object, 100 times lighter
    const auto heavyGains = estimateStability(p);
    QVERIFY(heavyGains);
    QVERIFY(heavyGains->spectralRadius != light->spectralRadius);
    QCOMPARE(heavyGains->spectralRadius, afresh(p));
  }

  void gainChangedIsComputedAgain() {
    const ArmModel model = *ArmModel::uniform(10, 0.08, 0.3);
    StabilityProblem p = rk4Problem(model);
    const auto before = estimateStability(p);
    QVERIFY(before);
    p.kp[3] = 400.0;
    const auto after = estimateStability(p);
    QVERIFY(after);
    QVERIFY(after->spectralRadius != before->spectralRadius);
    QCOMPARE(after->spectralRadius, afresh(p));
  }
};

QTEST_APPLESS_MAIN(TestStabilityRemembered)
#include "test_stability_remembered.moc"
