// SPDX-License-Identifier: GPL-3.0-or-later
// Inverse dynamics (RNEA) against closed forms for one and two links, and bias forces.
#include <QtTest>

#include <cmath>
#include <random>

#include "support/dynamics_test_arms.hpp"
#include "posturelab/dynamics/bias_forces.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"

using namespace posturelab;

namespace {

constexpr double kClosedFormTolerance = 1e-13;  // relative; closed forms are exact
constexpr int kStates = 100;

}  // namespace

class TestInverseDynamics : public QObject {
  Q_OBJECT
 private slots:
  void pendulumClosedForm() {
    // τ = (I + m c²) q̈ + m g c cos q + b q̇.
    const ArmModel arm = testing::pendulum(0.07);
    DynamicsWorkspace ws(arm);
    std::mt19937 rng(3);
    Eigen::VectorXd tau(1);
    for (int k = 0; k < kStates; ++k) {
      const Eigen::VectorXd q = testing::randomVector(1, M_PI, rng);
      const Eigen::VectorXd qd = testing::randomVector(1, 3.0, rng);
      const Eigen::VectorXd qdd = testing::randomVector(1, 5.0, rng);
      inverseDynamics(arm, ws, q, qd, qdd, tau);
      const double expected = (0.03 + 2.0 * 0.04) * qdd[0] + 2.0 * 9.81 * 0.2 * std::cos(q[0]) + 0.07 * qd[0];
      QVERIFY2(std::abs(tau[0] - expected) <= kClosedFormTolerance * std::max(1.0, std::abs(expected)),
               qPrintable(QString("τ = %1, closed form %2").arg(tau[0], 0, 'g', 17).arg(expected, 0, 'g', 17)));
    }
  }
  void twoLinkClosedForm() {
    // The textbook two-link arm (relative angles):
    // M11 = I1' + I2' + m2 L1² + 2 m2 L1 c2 cos q2, M12 = I2' + m2 L1 c2 cos q2, M22 = I2',
    // c1 = −m2 L1 c2 sin q2 (2 q̇1 q̇2 + q̇2²), c2 = m2 L1 c2 sin q2 q̇1²,
    // g1 = g (m1 c1 + m2 L1) cos q1 + g m2 c2 cos(q1 + q2), g2 = g m2 c2 cos(q1 + q2),
    // with I' = I + m c² about the joint.
    std::mt19937 rng(5);
    const ArmModel arm = testing::randomArm(2, 9.81, rng);
    DynamicsWorkspace ws(arm);
    const double L1 = arm.lengths()[0], m1 = arm.masses()[0], m2 = arm.masses()[1];
    const double a1 = arm.comOffsets()[0], a2 = arm.comOffsets()[1];
    const double I1 = arm.inertias()[0] + m1 * a1 * a1, I2 = arm.inertias()[1] + m2 * a2 * a2;
    const double g = arm.gravity();
    Eigen::VectorXd tau(2), h(2);
    for (int k = 0; k < kStates; ++k) {
      const Eigen::VectorXd q = testing::randomVector(2, M_PI, rng);
      const Eigen::VectorXd qd = testing::randomVector(2, 3.0, rng);
      const Eigen::VectorXd qdd = testing::randomVector(2, 5.0, rng);
      const double cross = m2 * L1 * a2;
      Eigen::Matrix2d M;
      M << I1 + I2 + m2 * L1 * L1 + 2 * cross * std::cos(q[1]), I2 + cross * std::cos(q[1]),
          I2 + cross * std::cos(q[1]), I2;
      const Eigen::Vector2d c(-cross * std::sin(q[1]) * (2 * qd[0] * qd[1] + qd[1] * qd[1]),
                              cross * std::sin(q[1]) * qd[0] * qd[0]);
      const Eigen::Vector2d gravity(g * (m1 * a1 + m2 * L1) * std::cos(q[0]) + g * m2 * a2 * std::cos(q[0] + q[1]),
                                    g * m2 * a2 * std::cos(q[0] + q[1]));
      const Eigen::Vector2d friction = arm.frictions().cwiseProduct(qd);
      const Eigen::VectorXd expected = M * qdd + c + gravity + friction;
      inverseDynamics(arm, ws, q, qd, qdd, tau);
      QVERIFY2(testing::relativeError(tau, expected) <= kClosedFormTolerance,
               qPrintable(QString::number(testing::relativeError(tau, expected))));
      biasForces(arm, ws, q, qd, h);
      const Eigen::VectorXd expectedBias = c + gravity + friction;
      QVERIFY(testing::relativeError(h, expectedBias) <= kClosedFormTolerance);
    }
  }
  void torqueIsMassMatrixTimesAccelerationPlusBias() {
    // τ = M q̈ + h with M from CRBA and h from biasForces, n up to 1000.
    for (int n : {1, 3, 10, 100, 1000}) {
      std::mt19937 rng(static_cast<unsigned>(n));
      const ArmModel arm = testing::randomArm(n, 9.81, rng);
      DynamicsWorkspace ws(arm);
      Eigen::VectorXd tau(n), h(n);
      Eigen::MatrixXd M(n, n);
      double worst = 0.0;
      for (int k = 0; k < (n >= 1000 ? 5 : 30); ++k) {
        const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng);
        const Eigen::VectorXd qd = testing::randomVector(n, 2.0, rng);
        const Eigen::VectorXd qdd = testing::randomVector(n, 5.0, rng);
        inverseDynamics(arm, ws, q, qd, qdd, tau);
        biasForces(arm, ws, q, qd, h);
        massMatrix(arm, ws, q, M);
        const Eigen::VectorXd expected = M * qdd + h;
        worst = std::max(worst, testing::relativeError(tau, expected));
      }
      const double tolerance = 1e-15 * 50.0 * n;  // round-off of sums over n links
      qInfo("n=%d: worst ‖τ − (M q̈ + h)‖∞/‖τ‖∞ = %.2e", n, worst);
      QVERIFY2(worst <= tolerance, qPrintable(QString::number(worst)));
    }
  }
  void frictionIsATorqueTheMotorOvercomes() {
    // Only b∘q̇ changes when friction is added.
    ArmDefinition definition;
    definition.links.assign(4, LinkDefinition{0.1, 0.4, {}, {}, 0.0});
    const ArmModel frictionless = *ArmModel::create(definition);
    for (auto& link : definition.links) link.friction = 0.3;
    const ArmModel rough = *ArmModel::create(definition);
    DynamicsWorkspace ws(rough);
    std::mt19937 rng(8);
    const Eigen::VectorXd q = testing::randomVector(4, 1.0, rng), qd = testing::randomVector(4, 1.0, rng),
                          qdd = testing::randomVector(4, 1.0, rng);
    Eigen::VectorXd smooth(4), withFriction(4);
    inverseDynamics(frictionless, ws, q, qd, qdd, smooth);
    inverseDynamics(rough, ws, q, qd, qdd, withFriction);
    QVERIFY(testing::relativeError(withFriction - smooth, 0.3 * qd) <= kClosedFormTolerance);
  }
};

QTEST_APPLESS_MAIN(TestInverseDynamics)
#include "test_inverse_dynamics.moc"
