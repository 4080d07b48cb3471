// SPDX-License-Identifier: GPL-3.0-or-later
// The posture map q = Jλ·λ (paper eq. 6, section 4.1) and its Moore–Penrose pseudo-inverse.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/SVD>

#include "posturelab/kinematics/posture_jacobian.hpp"

using posturelab::Posture;
using posturelab::PostureJacobian;

namespace {

/// Entries of Jλ vs the paper's printed formulas [rad/rad].
constexpr double kEntryTolerance = 1e-14;
/// Penrose identities, scaled by ‖J‖·‖J⁺‖.
constexpr double kPenroseTolerance = 1e-12;
/// Central-difference step of the finite differences of (6).
constexpr double kDifferenceStep = 1e-6;

/// The paper's (6), written out independently: joint angles of an n-link arm for λ.
Eigen::VectorXd paperJointAngles(int n, const Posture& l) {
  const double pi = std::numbers::pi;
  Eigen::VectorXd q(n);
  q[0] = l[0] * std::sin(pi / n) + l[1] * (1.0 - std::cos(pi / n)) + l[2];
  for (int i = 2; i <= n; ++i)
    q[i - 1] = l[0] * (std::sin(pi / n * (2 * i - 1)) - std::sin(pi / n * (2 * i - 3))) -
               l[1] * (std::cos(pi / n * (2 * i - 1)) - std::cos(pi / n * (2 * i - 3)));
  return q;
}

/// The paper's printed Jλ of section 4.1.
Eigen::MatrixX3d paperJacobian(int n) {
  const double pi = std::numbers::pi;
  Eigen::MatrixX3d j(n, 3);
  j.row(0) << std::sin(pi / n), 1.0 - std::cos(pi / n), 1.0;
  for (int i = 2; i <= n; ++i)
    j.row(i - 1) << std::sin(pi / n * (2 * i - 1)) - std::sin(pi / n * (2 * i - 3)),
        std::cos(pi / n * (2 * i - 3)) - std::cos(pi / n * (2 * i - 1)), 0.0;
  return j;
}

}  // namespace

class TestPostureMap : public QObject {
  Q_OBJECT
 private slots:
  void sizes_data() {
    QTest::addColumn<int>("links");
    for (const int n : {1, 2, 3, 10, 1000, 2000}) QTest::newRow(std::to_string(n).c_str()) << n;
  }

  void matchesThePaperPrintedEntries_data() { sizes_data(); }
  void matchesThePaperPrintedEntries() {
    QFETCH(int, links);
    const PostureJacobian map(links, 0.08);
    QCOMPARE(map.links(), links);
    QVERIFY(std::abs(map.curveLength() - 0.08 * links) < 1e-12 * links);
    QVERIFY((map.jacobian() - paperJacobian(links)).cwiseAbs().maxCoeff() < kEntryTolerance);
  }

  void matchesFiniteDifferencesOfEquation6_data() { sizes_data(); }
  void matchesFiniteDifferencesOfEquation6() {
    QFETCH(int, links);
    const PostureJacobian map(links, 1.0 / links);
    const Posture lambda(0.4, -0.9, 0.3);
    for (int j = 0; j < 3; ++j) {
      const Posture step = kDifferenceStep * Posture::Unit(j);
      const Eigen::VectorXd column =
          (paperJointAngles(links, lambda + step) - paperJointAngles(links, lambda - step)) / (2.0 * kDifferenceStep);
      QVERIFY((column - map.jacobian().col(j)).cwiseAbs().maxCoeff() < 1e-9);
    }
    QVERIFY((map.jointAngles(lambda) - paperJointAngles(links, lambda)).cwiseAbs().maxCoeff() < 1e-14);
  }

  void unequalLinksUseMidpoints() {
    // Links of 0.1, 0.3, 0.2: α at midpoints 0.05, 0.25, 0.5 of ℓ = 0.6, differences of α.
    Eigen::VectorXd lengths(3);
    lengths << 0.1, 0.3, 0.2;
    const PostureJacobian map(lengths);
    const Posture lambda(0.7, 0.2, -0.4);
    const auto alpha = [&](double s) {
      const double w = 2.0 * std::numbers::pi / 0.6;
      return lambda[2] + lambda[0] * std::sin(w * s) - lambda[1] * std::cos(w * s) + lambda[1];
    };
    const Eigen::Vector3d expected(alpha(0.05), alpha(0.25) - alpha(0.05), alpha(0.5) - alpha(0.25));
    QVERIFY((map.jointAngles(lambda) - expected).cwiseAbs().maxCoeff() < 1e-14);
    QVERIFY(!PostureJacobian::create(Eigen::Vector3d(0.1, -0.2, 0.3)).ok());
    QVERIFY(PostureJacobian::create(Eigen::Vector3d(0.1, -0.2, 0.3)).error().find("link 2") != std::string::npos);
    QVERIFY(!PostureJacobian::create(0, 0.1).ok());
  }

  void pseudoInverseIsMoorePenrose_data() { sizes_data(); }
  void pseudoInverseIsMoorePenrose() {
    QFETCH(int, links);
    const PostureJacobian map(links, 0.08);
    const Eigen::MatrixXd j = map.jacobian();
    const Eigen::MatrixXd p = map.pseudoInverse();
    const double scale = j.norm() * p.norm();
    QVERIFY((j * p * j - j).norm() < kPenroseTolerance * scale * j.norm());
    QVERIFY((p * j * p - p).norm() < kPenroseTolerance * scale * p.norm());
    QVERIFY(((j * p).transpose() - j * p).norm() < kPenroseTolerance * scale);
    QVERIFY(((p * j).transpose() - p * j).norm() < kPenroseTolerance * scale);
    const int expectedRank = links == 1 ? 1 : (links == 2 ? 2 : 3);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
    svd.setThreshold(1e-12);
    QCOMPARE(static_cast<int>(svd.rank()), expectedRank);
  }

  void postureRoundTripAndResidual_data() { sizes_data(); }
  void postureRoundTripAndResidual() {
    QFETCH(int, links);
    const PostureJacobian map(links, 0.08);
    std::mt19937 random(static_cast<unsigned>(links));
    std::uniform_real_distribution<double> value(-2.0, 2.0);
    for (int trial = 0; trial < 20; ++trial) {
      const Posture lambda(value(random), value(random), value(random));
      Eigen::VectorXd q(links);
      map.jointAngles(lambda, q);
      QVERIFY(map.residual(q) < 1e-12 * (1.0 + q.norm()));
      if (links >= 3) {
        QVERIFY((map.posture(q) - lambda).norm() < 1e-10 * (1.0 + lambda.norm()));
      } else {
        // rank-deficient: J⁺q is the minimum-norm posture with the same joint angles
        QVERIFY((map.jointAngles(map.posture(q)) - q).norm() < 1e-12 * (1.0 + q.norm()));
        QVERIFY(map.posture(q).norm() <= lambda.norm() + 1e-12);
      }
      // a joint vector off the curve: residual = ‖q − J·J⁺q‖ computed independently
      Eigen::VectorXd off = q + 0.01 * Eigen::VectorXd::LinSpaced(links, -1.0, 1.0).array().square().matrix();
      const Eigen::MatrixXd j = map.jacobian();
      const double expected = (off - j * (j.completeOrthogonalDecomposition().solve(off))).norm();
      QVERIFY(std::abs(map.residual(off) - expected) < 1e-12);
    }
  }
};

QTEST_APPLESS_MAIN(TestPostureMap)
#include "test_posture_jacobian.moc"
