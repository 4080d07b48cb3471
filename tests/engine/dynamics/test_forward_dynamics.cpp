// SPDX-License-Identifier: GPL-3.0-or-later
// Forward dynamics (ABA): round trip with RNEA, dense reference solve, closed form, no allocation.
// Eigen's heap guard, live in Release too (support/eigen_malloc_guard.hpp), and every C++ heap
// allocation of the process counted (support/allocation_counter.hpp: std::vector and friends
// in the engine, which the Eigen guard cannot see).
#define EIGEN_RUNTIME_NO_MALLOC
#include "support/eigen_malloc_guard.hpp"
#include "support/allocation_counter.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <QtTest>

#include <cmath>
#include <random>

#include "support/dynamics_test_arms.hpp"
#include "posturelab/dynamics/bias_forces.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/energy.hpp"
#include "posturelab/dynamics/forward_dynamics.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"

using namespace posturelab;

namespace {

constexpr double kClosedFormTolerance = 1e-13;
// ABA ∘ RNEA round trip, relative to ‖q̈‖∞: the round-off grows with the conditioning of M
// (the dense LDLᵀ solve shows the same growth), measured ≈ 1e-15·n³ on random crumpled
// non-uniform arms; allowed 1e-14·n³, at least 1e-12.
double roundTripTolerance(int n) { return 1e-14 * std::max(100.0, static_cast<double>(n) * n * n); }
// The same round trip seen in torques, ‖RNEA(q, q̇, ABA(q, q̇, τ)) − τ‖∞ / ‖τ‖∞: measured
// ≈ 1e-16·n² (n ≥ 10; 1e-13 at n = 1 when τ is small); allowed 1e-14·n², at least 1e-12.
double torqueResidualTolerance(int n) { return 1e-12 * std::max(1.0, static_cast<double>(n) * n / 100.0); }

}  // namespace

class TestForwardDynamics : public QObject {
  Q_OBJECT
 private slots:
  void pendulumClosedForm() {
    // q̈ = (τ − m g c cos q − b q̇) / (I + m c²).
    const ArmModel arm = testing::pendulum(0.07);
    DynamicsWorkspace ws(arm);
    std::mt19937 rng(4);
    Eigen::VectorXd qdd(1);
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = testing::randomVector(1, M_PI, rng), qd = testing::randomVector(1, 3.0, rng),
                            tau = testing::randomVector(1, 2.0, rng);
      forwardDynamics(arm, ws, q, qd, tau, qdd);
      const double expected = (tau[0] - 2.0 * 9.81 * 0.2 * std::cos(q[0]) - 0.07 * qd[0]) / (0.03 + 0.08);
      QVERIFY(std::abs(qdd[0] - expected) <= kClosedFormTolerance * std::max(1.0, std::abs(expected)));
    }
  }
  void undoesInverseDynamics() {
    for (int n : {1, 2, 3, 10, 100, 1000}) {
      std::mt19937 rng(static_cast<unsigned>(17 + n));
      const ArmModel arm = testing::randomArm(n, 9.81, rng);
      DynamicsWorkspace ws(arm);
      Eigen::VectorXd tau(n), qdd(n);
      double worst = 0.0;
      for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng), qd = testing::randomVector(n, 2.0, rng),
                              qddIn = testing::randomVector(n, 5.0, rng);
        inverseDynamics(arm, ws, q, qd, qddIn, tau);
        forwardDynamics(arm, ws, q, qd, tau, qdd);
        worst = std::max(worst, testing::relativeError(qdd, qddIn));
      }
      qInfo("n=%d: worst ‖ABA(q, q̇, RNEA(q, q̇, q̈)) − q̈‖∞/‖q̈‖∞ = %.2e (tolerance %.1e)", n, worst,
            roundTripTolerance(n));
      QVERIFY2(worst <= roundTripTolerance(n), qPrintable(QString::number(worst)));
      double worstTorque = 0.0;
      Eigen::VectorXd tauBack(n);
      for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng), qd = testing::randomVector(n, 2.0, rng),
                              tauIn = testing::randomVector(n, 0.5, rng);
        forwardDynamics(arm, ws, q, qd, tauIn, qdd);
        inverseDynamics(arm, ws, q, qd, qdd, tauBack);
        worstTorque = std::max(worstTorque, testing::relativeError(tauBack, tauIn));
      }
      qInfo("n=%d: worst ‖RNEA(q, q̇, ABA(q, q̇, τ)) − τ‖∞/‖τ‖∞ = %.2e (tolerance %.1e)", n, worstTorque,
            torqueResidualTolerance(n));
      QVERIFY2(worstTorque <= torqueResidualTolerance(n), qPrintable(QString::number(worstTorque)));
    }
  }
  void matchesDenseSolve() {
    // Reference only: q̈ = M⁻¹ (τ − h) by LDLᵀ of the CRBA matrix.
    for (int n : {2, 10, 100}) {
      std::mt19937 rng(static_cast<unsigned>(29 + n));
      const ArmModel arm = testing::randomArm(n, 9.81, rng);
      DynamicsWorkspace ws(arm);
      Eigen::VectorXd qdd(n), h(n);
      Eigen::MatrixXd M(n, n);
      double worst = 0.0;
      for (int k = 0; k < 30; ++k) {
        const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng), qd = testing::randomVector(n, 2.0, rng),
                              tau = testing::randomVector(n, 0.5, rng);
        forwardDynamics(arm, ws, q, qd, tau, qdd);
        massMatrix(arm, ws, q, M);
        biasForces(arm, ws, q, qd, h);
        const Eigen::VectorXd reference = M.ldlt().solve(tau - h);
        worst = std::max(worst, testing::relativeError(qdd, reference));
      }
      qInfo("n=%d: worst ABA vs LDLT(M) relative error %.2e", n, worst);
      QVERIFY2(worst <= roundTripTolerance(n), qPrintable(QString::number(worst)));
    }
  }
  void controlStepAllocatesNothing() {
    // τ_ff = RNEA, PD, ABA, explicit Euler, and every other entry point, with Eigen's heap off.
    const int n = 50;
    std::mt19937 rng(31);
    const ArmModel arm = testing::randomArm(n, 9.81, rng);
    DynamicsWorkspace ws(arm);
    Eigen::VectorXd q = testing::randomVector(n, 1.0, rng), qd = testing::randomVector(n, 1.0, rng);
    const Eigen::VectorXd qDes = testing::randomVector(n, 1.0, rng), qdDes = testing::randomVector(n, 1.0, rng),
                          qddDes = testing::randomVector(n, 1.0, rng);
    Eigen::VectorXd tauFF(n), tau(n), qdd(n), h(n);
    Eigen::MatrixXd M(n, n);
    const double dt = 0.005, kp = 4.0, kv = 0.02;
    double energy = 0.0;
    const long newCallsBefore = testing::heapAllocations.load();
    Eigen::internal::set_is_malloc_allowed(false);
    for (int step = 0; step < 10; ++step) {
      inverseDynamics(arm, ws, qDes, qdDes, qddDes, tauFF);
      tau = tauFF + kv * (qdDes - qd) + kp * (qDes - q);
      forwardDynamics(arm, ws, q, qd, tau, qdd);
      q += dt * qd;
      qd += dt * qdd;
      biasForces(arm, ws, q, qd, h);
      massMatrix(arm, ws, q, M);
      energy += kineticEnergy(arm, ws, q, qd) + potentialEnergy(arm, ws, q);
    }
    Eigen::internal::set_is_malloc_allowed(true);
    const long newCalls = testing::heapAllocations.load() - newCallsBefore;
    QVERIFY(q.allFinite() && std::isfinite(energy));
    QCOMPARE(testing::failedEigenChecks.load(), 0);
    QCOMPARE(newCalls, 0L);
  }
  void heapGuardsAreArmed() {
    // Both guards see an allocation: a dynamic Eigen temporary, and a std::vector.
    const int before = testing::failedEigenChecks.load();
    const long newBefore = testing::heapAllocations.load();
    Eigen::VectorXd a = Eigen::VectorXd::Ones(8);
    Eigen::internal::set_is_malloc_allowed(false);
    const double norm = (a + a).eval().norm();
    Eigen::internal::set_is_malloc_allowed(true);
    std::vector<double> buffer(8, norm);
    QVERIFY(testing::failedEigenChecks.load() > before);
    QVERIFY(testing::heapAllocations.load() > newBefore + 0 && !buffer.empty());
    testing::failedEigenChecks = 0;
  }
};

QTEST_APPLESS_MAIN(TestForwardDynamics)
#include "test_forward_dynamics.moc"
