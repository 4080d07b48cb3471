// SPDX-License-Identifier: GPL-3.0-or-later
// Inverse and forward dynamics against MuJoCo (mj_inverse, mj_forward) on the same chain.
#include <QtTest>

#include <cstring>
#include <random>
#include <string>

#include "support/dynamics_test_arms.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/forward_dynamics.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "support/mujoco_chain.hpp"

using namespace posturelab;

namespace {

constexpr double kRelativeTolerance = 1e-9;  // the brief's bound, relative to ‖reference‖∞
constexpr int kStatesPerArm = 100;

struct Worst {
  double inverse = 0.0;
  double forward = 0.0;
};

Worst compareWithMujoco(const ArmModel& arm, std::mt19937& rng) {
  const int n = arm.links();
  auto chain = testing::makeMujocoChain(arm);
  if (!chain->model) throw std::runtime_error("MuJoCo refused the chain: " + chain->error);
  if (chain->model->nv != n) throw std::runtime_error("MuJoCo chain has the wrong size");
  DynamicsWorkspace ws(arm);
  Eigen::VectorXd tau(n), qdd(n), reference(n);
  Worst worst;
  for (int k = 0; k < kStatesPerArm; ++k) {
    const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng);
    const Eigen::VectorXd qd = testing::randomVector(n, 2.0, rng);
    const Eigen::VectorXd qddIn = testing::randomVector(n, 5.0, rng);
    const Eigen::VectorXd tauIn = testing::randomVector(n, 0.5, rng);
    mjData* d = chain->data;
    std::memcpy(d->qpos, q.data(), sizeof(double) * n);
    std::memcpy(d->qvel, qd.data(), sizeof(double) * n);
    std::memcpy(d->qacc, qddIn.data(), sizeof(double) * n);
    mju_zero(d->qfrc_applied, n);
    mj_inverse(chain->model, d);
    reference = Eigen::Map<const Eigen::VectorXd>(d->qfrc_inverse, n);
    inverseDynamics(arm, ws, q, qd, qddIn, tau);
    worst.inverse = std::max(worst.inverse, testing::relativeError(tau, reference));

    std::memcpy(d->qpos, q.data(), sizeof(double) * n);
    std::memcpy(d->qvel, qd.data(), sizeof(double) * n);
    std::memcpy(d->qfrc_applied, tauIn.data(), sizeof(double) * n);
    mj_forward(chain->model, d);
    reference = Eigen::Map<const Eigen::VectorXd>(d->qacc, n);
    forwardDynamics(arm, ws, q, qd, tauIn, qdd);
    worst.forward = std::max(worst.forward, testing::relativeError(qdd, reference));
  }
  return worst;
}

}  // namespace

class TestDynamicsMujoco : public QObject {
  Q_OBJECT
 private slots:
  void chainLoadsAtEightyLinks() {
    std::mt19937 rng(1);
    const ArmModel arm = testing::randomArm(80, 9.81, rng);
    auto chain = testing::makeMujocoChain(arm);
    QVERIFY2(chain->model, chain->error.c_str());
    QCOMPARE(chain->model->nv, 80);
    QCOMPARE(chain->model->nbody, 81);
  }

  void matchesMujoco_data() {
    QTest::addColumn<int>("links");
    QTest::addColumn<double>("gravity");
    QTest::addColumn<bool>("uniform");
    for (int n : {1, 2, 3, 10, 40, 80})
      for (double g : {0.0, 9.81})
        for (bool uniform : {false, true}) {
          const std::string name = "n=" + std::to_string(n) + (g > 0 ? " gravity" : " no-gravity") +
                                   (uniform ? " uniform" : " non-uniform");
          QTest::newRow(name.c_str()) << n << g << uniform;
        }
  }
  void matchesMujoco() {
    QFETCH(int, links);
    QFETCH(double, gravity);
    QFETCH(bool, uniform);
    std::mt19937 rng(static_cast<unsigned>(1000 * links + (gravity > 0) * 7 + uniform));
    const ArmModel arm =
        uniform ? *ArmModel::uniform(links, 0.08, 0.3, gravity) : testing::randomArm(links, gravity, rng);
    const Worst worst = compareWithMujoco(arm, rng);
    qInfo("n=%d g=%.2f %s: worst relative error  RNEA vs mj_inverse %.2e  ABA vs mj_forward %.2e", links,
          gravity, uniform ? "uniform" : "non-uniform", worst.inverse, worst.forward);
    QVERIFY2(worst.inverse <= kRelativeTolerance, qPrintable(QString::number(worst.inverse)));
    QVERIFY2(worst.forward <= kRelativeTolerance, qPrintable(QString::number(worst.forward)));
  }
};

QTEST_APPLESS_MAIN(TestDynamicsMujoco)
#include "test_dynamics_mujoco.moc"
