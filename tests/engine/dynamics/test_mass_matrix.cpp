// SPDX-License-Identifier: GPL-3.0-or-later
// Mass matrix (CRBA): columns from RNEA, symmetry, positive definiteness, two-link closed form.
#include <QtTest>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "support/dynamics_test_arms.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"

using namespace posturelab;

namespace {

// Both algorithms sum O(n) terms of the same size: allowed 1e-15·50·n relative to max |M_ij|.
double columnTolerance(int n) { return 1e-15 * 50.0 * n; }

}  // namespace

class TestMassMatrix : public QObject {
  Q_OBJECT
 private slots:
  void columnsAreInverseDynamicsOfUnitAccelerations() {
    // M e_j = RNEA(q, 0, e_j) without gravity and friction.
    for (int n : {1, 2, 3, 10, 100, 1000}) {
      std::mt19937 rng(static_cast<unsigned>(41 + n));
      const ArmModel withGravity = testing::randomArm(n, 9.81, rng);
      ArmDefinition definition;
      for (int i = 0; i < n; ++i)
        definition.links.push_back(LinkDefinition{withGravity.lengths()[i], withGravity.masses()[i],
                                                  withGravity.comOffsets()[i], withGravity.inertias()[i], 0.3});
      const ArmModel arm = *ArmModel::create(definition);  // gravity 0, friction irrelevant at q̇ = 0
      DynamicsWorkspace ws(arm);
      const Eigen::VectorXd q = testing::randomVector(n, M_PI, rng);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      Eigen::MatrixXd M(n, n), fromRnea(n, n);
      massMatrix(arm, ws, q, M);
      Eigen::VectorXd unit = Eigen::VectorXd::Zero(n), column(n);
      for (int j = 0; j < n; ++j) {
        unit[j] = 1.0;
        inverseDynamics(arm, ws, q, zero, unit, column);
        fromRnea.col(j) = column;
        unit[j] = 0.0;
      }
      const double scale = M.cwiseAbs().maxCoeff();
      const double error = (M - fromRnea).cwiseAbs().maxCoeff() / scale;
      const double asymmetry = (M - M.transpose()).cwiseAbs().maxCoeff() / scale;
      qInfo("n=%d: max |CRBA − RNEA columns| / max |M| = %.2e", n, error);
      QVERIFY2(error <= columnTolerance(n), qPrintable(QString::number(error)));
      QCOMPARE_EQ(asymmetry, 0.0);  // CRBA writes both triangles from one number
    }
  }
  void positiveDefinite() {
    for (int n : {1, 2, 10, 100}) {
      std::mt19937 rng(static_cast<unsigned>(53 + n));
      const ArmModel arm = testing::randomArm(n, 0.0, rng);
      DynamicsWorkspace ws(arm);
      Eigen::MatrixXd M(n, n);
      for (int k = 0; k < 20; ++k) {
        massMatrix(arm, ws, testing::randomVector(n, M_PI, rng), M);
        const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
        QVERIFY2(eigenvalues.minCoeff() > 0.0, qPrintable(QString::number(eigenvalues.minCoeff())));
        QCOMPARE(M.llt().info(), Eigen::Success);
      }
    }
  }
  void twoLinkClosedForm() {
    // M11 = I1' + I2' + m2 L1² + 2 m2 L1 c2 cos q2, M12 = I2' + m2 L1 c2 cos q2, M22 = I2'.
    std::mt19937 rng(61);
    const ArmModel arm = testing::randomArm(2, 0.0, rng);
    DynamicsWorkspace ws(arm);
    const double L1 = arm.lengths()[0], m1 = arm.masses()[0], m2 = arm.masses()[1];
    const double a1 = arm.comOffsets()[0], a2 = arm.comOffsets()[1];
    const double I1 = arm.inertias()[0] + m1 * a1 * a1, I2 = arm.inertias()[1] + m2 * a2 * a2;
    Eigen::MatrixXd M(2, 2);
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd q = testing::randomVector(2, M_PI, rng);
      massMatrix(arm, ws, q, M);
      Eigen::Matrix2d expected;
      const double cross = m2 * L1 * a2 * std::cos(q[1]);
      expected << I1 + I2 + m2 * L1 * L1 + 2 * cross, I2 + cross, I2 + cross, I2;
      QVERIFY((M - expected).cwiseAbs().maxCoeff() <= 1e-15 * expected.cwiseAbs().maxCoeff() * 10);
    }
  }
};

QTEST_APPLESS_MAIN(TestMassMatrix)
#include "test_mass_matrix.moc"
