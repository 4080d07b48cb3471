// SPDX-License-Identifier: GPL-3.0-or-later
// Energy: closed forms, ½ q̇ᵀ M q̇, conservation in free motion (RK4), and the power balance.
#include <QtTest>

#include <cmath>
#include <random>

#include "support/dynamics_test_arms.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/energy.hpp"
#include "posturelab/dynamics/forward_dynamics.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"

using namespace posturelab;

namespace {

constexpr double kClosedFormTolerance = 1e-13;
constexpr double kConservationTolerance = 1e-8;  // over 1 s at 1e-4 s, RK4, without gravity
// With gravity the arm falls and whips (|q̇| ≈ 20 rad/s after 1 s): RK4's truncation dominates,
// so the bound is looser and the error must fall with the fourth power of the step.
constexpr double kFallingConservationTolerance = 1e-5;
constexpr double kFourthOrderRatio = 12.0;  // halving dt must divide the error by ≥ 12 (ideal 16)
// Richardson-extrapolated central differences, h = 1e-4 s: truncation O(h⁴) and round-off
// ε·E/h, which grows with n as the crumpled arm's accelerations and energy do.
double powerTolerance(int n) { return 1e-9 * std::max(1.0, static_cast<double>(n)); }

struct State {
  Eigen::VectorXd q, qd;
};

double totalEnergy(const ArmModel& arm, DynamicsWorkspace& ws, const State& x) {
  return kineticEnergy(arm, ws, x.q, x.qd) + potentialEnergy(arm, ws, x.q);
}

/// One classical RK4 step of (q, q̇)' = (q̇, ABA(q, q̇, τ)).
void rk4Step(const ArmModel& arm, DynamicsWorkspace& ws, const Eigen::VectorXd& tau, double dt, State& x) {
  const int n = arm.links();
  Eigen::VectorXd k1q = x.qd, k1v(n), k2q(n), k2v(n), k3q(n), k3v(n), k4q(n), k4v(n);
  forwardDynamics(arm, ws, x.q, x.qd, tau, k1v);
  k2q = x.qd + 0.5 * dt * k1v;
  forwardDynamics(arm, ws, x.q + 0.5 * dt * k1q, k2q, tau, k2v);
  k3q = x.qd + 0.5 * dt * k2v;
  forwardDynamics(arm, ws, x.q + 0.5 * dt * k2q, k3q, tau, k3v);
  k4q = x.qd + dt * k3v;
  forwardDynamics(arm, ws, x.q + dt * k3q, k4q, tau, k4v);
  x.q += dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  x.qd += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

}  // namespace

class TestEnergy : public QObject {
  Q_OBJECT
 private slots:
  void pendulumClosedForm() {
    // T = ½ (I + m c²) q̇², V = m g c sin q.
    const ArmModel arm = testing::pendulum(0.0);
    DynamicsWorkspace ws(arm);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.7), qd = Eigen::VectorXd::Constant(1, -1.3);
    QVERIFY(std::abs(kineticEnergy(arm, ws, q, qd) - 0.5 * 0.11 * 1.69) < kClosedFormTolerance);
    QVERIFY(std::abs(potentialEnergy(arm, ws, q) - 2.0 * 9.81 * 0.2 * std::sin(0.7)) < kClosedFormTolerance);
  }
  void potentialOfAStraightVerticalArm() {
    // Pointing up: V = g Σ m_i (Σ_{j<i} L_j + c_i); the rest of the arm straight (q_i = 0).
    std::mt19937 rng(71);
    const ArmModel arm = testing::randomArm(7, 9.81, rng);
    DynamicsWorkspace ws(arm);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q[0] = M_PI / 2;
    double expected = 0.0, height = 0.0;
    for (int i = 0; i < 7; ++i) {
      expected += 9.81 * arm.masses()[i] * (height + arm.comOffsets()[i]);
      height += arm.lengths()[i];
    }
    QVERIFY(std::abs(potentialEnergy(arm, ws, q) - expected) < kClosedFormTolerance * expected);
    const ArmModel weightless = *ArmModel::uniform(3, 0.1, 1.0, 0.0);
    DynamicsWorkspace ws0(weightless);
    QCOMPARE_EQ(potentialEnergy(weightless, ws0, Eigen::VectorXd::Constant(3, 1.0)), 0.0);
  }
  void kineticIsHalfQdotMQdot() {
    for (int n : {1, 3, 10, 100, 1000}) {
      std::mt19937 rng(static_cast<unsigned>(73 + n));
      const ArmModel arm = testing::randomArm(n, 0.0, rng);
      DynamicsWorkspace ws(arm);
      Eigen::MatrixXd M(n, n);
      const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng), qd = testing::randomVector(n, 2.0, rng);
      massMatrix(arm, ws, q, M);
      const double expected = 0.5 * qd.dot(M * qd);
      const double relative = std::abs(kineticEnergy(arm, ws, q, qd) - expected) / expected;
      qInfo("n=%d: |T − ½ q̇ᵀMq̇| / T = %.2e", n, relative);
      QVERIFY(relative <= 1e-15 * 50.0 * n);
    }
  }
  void freeMotionConservesEnergy_data() {
    QTest::addColumn<bool>("uniform");
    QTest::addColumn<double>("gravity");
    QTest::newRow("paper arm, no gravity") << true << 0.0;
    QTest::newRow("paper arm, gravity") << true << 9.81;
    QTest::newRow("non-uniform arm, no gravity") << false << 0.0;
    QTest::newRow("non-uniform arm, gravity") << false << 9.81;
  }
  void freeMotionConservesEnergy() {
    // n = 10, no friction, no torque: RK4 at 1e-4 s for 1 s.
    QFETCH(bool, uniform);
    QFETCH(double, gravity);
    std::mt19937 rng(79);
    const ArmModel arm = uniform ? *ArmModel::uniform(10, 0.08, 0.3, gravity) : testing::randomArm(10, gravity, rng, 0.0);
    DynamicsWorkspace ws(arm);
    const State initial{testing::randomVector(10, 1.0, rng), testing::randomVector(10, 1.0, rng)};
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(10);
    const double start = totalEnergy(arm, ws, initial);
    const double scale = std::abs(start) + kineticEnergy(arm, ws, initial.q, initial.qd);
    const auto worstDrift = [&](double dt, State& x) {
      double worst = 0.0;
      for (int step = 0; step < static_cast<int>(std::lround(1.0 / dt)); ++step) {
        rk4Step(arm, ws, tau, dt, x);
        worst = std::max(worst, std::abs(totalEnergy(arm, ws, x) - start) / scale);
      }
      return worst;
    };
    State x = initial;
    const double worst = worstDrift(1e-4, x);
    qInfo("n=10: worst |E(t) − E(0)| / (|E(0)| + T(0)) over 1 s at dt = 1e-4 s: %.2e, final |q̇|∞ = %.1f rad/s",
          worst, x.qd.lpNorm<Eigen::Infinity>());
    QVERIFY(x.qd.norm() > 0.1);  // the arm moved
    if (gravity == 0.0) {
      QVERIFY2(worst <= kConservationTolerance, qPrintable(QString::number(worst)));
      return;
    }
    State fine = initial;
    const double worstFine = worstDrift(5e-5, fine);
    qInfo("      at dt = 5e-5 s: %.2e (ratio %.1f)", worstFine, worst / worstFine);
    QVERIFY2(worst <= kFallingConservationTolerance, qPrintable(QString::number(worst)));
    QVERIFY2(worst >= kFourthOrderRatio * worstFine, qPrintable(QString::number(worst / worstFine)));
  }
  void powerBalance() {
    // d/dt (T + V) = q̇ᵀ (τ − b q̇), the rate by a central difference along (q̇, q̈).
    for (int n : {1, 2, 10, 100, 1000}) {
      std::mt19937 rng(static_cast<unsigned>(83 + n));
      const ArmModel arm = testing::randomArm(n, 9.81, rng, 0.5);
      DynamicsWorkspace ws(arm);
      const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng), qd = testing::randomVector(n, 1.0, rng),
                            tau = testing::randomVector(n, 0.5, rng);
      Eigen::VectorXd qdd(n);
      forwardDynamics(arm, ws, q, qd, tau, qdd);
      const auto centralDifference = [&](double h) {
        const State ahead{q + h * qd, qd + h * qdd}, behind{q - h * qd, qd - h * qdd};
        return (totalEnergy(arm, ws, ahead) - totalEnergy(arm, ws, behind)) / (2 * h);
      };
      const double h = 1e-4;
      const double rate = (4.0 * centralDifference(0.5 * h) - centralDifference(h)) / 3.0;
      const Eigen::VectorXd frictionTorque = arm.frictions().cwiseProduct(qd);
      const double power = qd.dot(tau - frictionTorque);
      const double scale = qd.cwiseAbs().dot(tau.cwiseAbs() + frictionTorque.cwiseAbs());
      const double relative = std::abs(rate - power) / scale;
      qInfo("n=%d: |dE/dt − q̇ᵀ(τ − b q̇)| / Σ|q̇||τ| = %.2e", n, relative);
      QVERIFY2(relative <= powerTolerance(n), qPrintable(QString::number(relative)));
    }
  }
};

QTEST_APPLESS_MAIN(TestEnergy)
#include "test_energy.moc"
