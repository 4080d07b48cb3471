// SPDX-License-Identifier: GPL-3.0-or-later
// Inverse kinematics (paper eq. 5), its α0 interval, and the tip-exact refinement.
#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <boost/math/special_functions/bessel.hpp>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"

using posturelab::IkBranch;
using posturelab::Posture;

namespace {

/// Forward ∘ inverse: end point of the returned posture vs the target, relative to ℓ.
constexpr double kRoundTripTolerance = 1e-10;
/// J0(J0⁻¹(r)) − r.
constexpr double kInverseJ0Tolerance = 1e-14;
/// Tip-exact refinement target: 1e-12 of the arm length.
constexpr double kTipExactTolerance = 1e-12;

bool finitePosture(const Posture& p) { return p.allFinite(); }

}  // namespace

class TestInverseKinematics : public QObject {
  Q_OBJECT
 private slots:
  void inverseJ0RoundTripsIncludingEnds() {
    QCOMPARE_EQ(*posturelab::restrictedInverseJ0(1.0), 0.0);
    QCOMPARE(*posturelab::restrictedInverseJ0(0.0), posturelab::kFirstZeroOfJ0);
    for (int k = 0; k <= 1000; ++k) {
      const double r = k / 1000.0;
      const auto a = posturelab::restrictedInverseJ0(r);
      QVERIFY2(a.ok(), a.error().c_str());
      QVERIFY(*a >= 0.0 && *a <= posturelab::kFirstZeroOfJ0);
      QVERIFY(std::abs(boost::math::cyl_bessel_j(0, *a) - r) < kInverseJ0Tolerance);
    }
    // A → J0(A) → A where J0′ = −J1 is not small (well conditioned)
    for (int k = 1; k < 100; ++k) {
      const double a = posturelab::kFirstZeroOfJ0 * k / 100.0;
      const double back = *posturelab::restrictedInverseJ0(boost::math::cyl_bessel_j(0, a));
      QVERIFY(std::abs(back - a) < 1e-12 / std::max(boost::math::cyl_bessel_j(1, a), 1e-3));
    }
    for (const double bad : {-1e-9, 1.0 + 1e-12, std::nan(""), std::numeric_limits<double>::infinity()}) {
      const auto refused = posturelab::restrictedInverseJ0(bad);
      QVERIFY(!refused.ok());
      QVERIFY(!refused.error().empty());
    }
  }

  void inverseOfForwardOverRandomTargetsBothBranches() {
    std::mt19937 random(2024);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int checked = 0;
    for (int trial = 0; trial < 400; ++trial) {
      const double ell = 0.2 + 5.0 * unit(random);
      const double d = ell * (0.02 + 0.97 * unit(random));
      const double direction = std::numbers::pi * (2.0 * unit(random) - 1.0);
      const Eigen::Vector2d target = d * Eigen::Vector2d(std::cos(direction), std::sin(direction));
      const auto range = posturelab::reachableAlpha0(target, ell);
      QVERIFY2(range.ok(), range.error().c_str());
      const double alpha0 = range->lo + (range->hi - range->lo) * unit(random);
      for (const IkBranch branch : {IkBranch::Plus, IkBranch::Minus}) {
        const auto lambda = posturelab::inverseKinematics(target, alpha0, ell, branch);
        QVERIFY2(lambda.ok(), lambda.error().c_str());
        QVERIFY(finitePosture(*lambda));
        QCOMPARE((*lambda)[2], alpha0);
        QVERIFY(branch == IkBranch::Plus ? (*lambda)[0] >= 0.0 : (*lambda)[0] <= 0.0);
        const Eigen::Vector2d end = posturelab::serpenoidEndPoint(*lambda, ell);
        QVERIFY2((end - target).norm() < kRoundTripTolerance * ell,
                 qPrintable(QString("trial %1: %2").arg(trial).arg((end - target).norm())));
        ++checked;
      }
    }
    QVERIFY(checked >= 400);
  }

  void inverseRecoversThePosture() {
    // λ → end point → λ for postures well inside the disc √(a1²+a2²) < j0,1 (where J0′ ≠ 0)
    std::mt19937 random(99);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
      const double amplitude = 0.2 + 2.0 * unit(random);
      const double phase = 2.0 * std::numbers::pi * unit(random);
      const Posture lambda(amplitude * std::cos(phase), amplitude * std::sin(phase), 4.0 * unit(random) - 2.0);
      if (std::abs(lambda[0]) < 0.05) continue;  // a1 = ±√(A² − a2²) is ill conditioned at a1 = 0
      const double ell = 1.7;
      const auto back = posturelab::inverseKinematics(posturelab::serpenoidEndPoint(lambda, ell), lambda[2], ell,
                                                      lambda[0] >= 0.0 ? IkBranch::Plus : IkBranch::Minus);
      QVERIFY2(back.ok(), back.error().c_str());
      QVERIFY2((*back - lambda).norm() < 1e-9, qPrintable(QString("trial %1: %2").arg(trial).arg((*back - lambda).norm())));
    }
  }

  void alpha0IntervalEnds() {
    const double ell = 3.5;
    const Eigen::Vector2d target(1.8, -1.1);
    const auto range = posturelab::reachableAlpha0(target, ell);
    QVERIFY(range.ok());
    const double amplitude = *posturelab::restrictedInverseJ0(target.norm() / ell);
    QVERIFY(std::abs(range->hi - range->lo - 2.0 * amplitude) < 1e-14);
    constexpr double kJust = 1e-9;
    for (const double inside : {range->lo + kJust, range->hi - kJust, range->lo, range->hi}) {
      const auto lambda = posturelab::inverseKinematics(target, inside, ell);
      QVERIFY2(lambda.ok(), lambda.error().c_str());
      QVERIFY((posturelab::serpenoidEndPoint(*lambda, ell) - target).norm() < kRoundTripTolerance * ell);
    }
    for (const double outside : {range->lo - kJust, range->hi + kJust}) {
      const auto refused = posturelab::inverseKinematics(target, outside, ell);
      QVERIFY(!refused.ok());
      QVERIFY2(refused.error().find("interval") != std::string::npos, refused.error().c_str());
    }
    // α0 is an angle: the interval shifted by 2π is reachable too
    QVERIFY(posturelab::inverseKinematics(target, range->lo + 2.0 * std::numbers::pi + kJust, ell).ok());
  }

  void beyondReachIsRefusedWithDistanceAndLength() {
    const auto refused = posturelab::inverseKinematics({3.0, 2.0}, 0.0, 3.5);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().find("3.605551275") != std::string::npos && refused.error().find("3.5") != std::string::npos,
             refused.error().c_str());
    QVERIFY(!posturelab::reachableAlpha0({3.0, 2.0}, 3.5).ok());
    QVERIFY(!posturelab::inverseKinematics({std::nan(""), 0.0}, 0.0, 3.5).ok());
    QVERIFY(!posturelab::inverseKinematics({1.0, 0.0}, std::numeric_limits<double>::infinity(), 3.5).ok());
    QVERIFY(!posturelab::inverseKinematics({1.0, 0.0}, 0.0, -1.0).ok());
  }

  void fullReachAndBase() {
    const double ell = 2.0;
    // exactly at full reach: A = 0, only α0 = direction, straight arm
    const double direction = 0.7;
    const Eigen::Vector2d end = ell * Eigen::Vector2d(std::cos(direction), std::sin(direction));
    const auto straight = posturelab::inverseKinematics(end, direction, ell);
    QVERIFY2(straight.ok(), straight.error().c_str());
    QVERIFY(straight->head<2>().norm() < 1e-7);
    QVERIFY(!posturelab::inverseKinematics(end, direction + 1e-6, ell).ok());
    // at the base: A = j0,1, every α0 reaches it
    const auto range = posturelab::reachableAlpha0(Eigen::Vector2d::Zero(), ell);
    QVERIFY(range.ok());
    QVERIFY(range->hi - range->lo >= 2.0 * std::numbers::pi - 1e-12);
    for (const double alpha0 : {-3.0, 0.0, 1.0, 3.1}) {
      for (const IkBranch branch : {IkBranch::Plus, IkBranch::Minus}) {
        const auto lambda = posturelab::inverseKinematics(Eigen::Vector2d::Zero(), alpha0, ell, branch);
        QVERIFY2(lambda.ok(), lambda.error().c_str());
        QVERIFY(std::abs(lambda->head<2>().norm() - posturelab::kFirstZeroOfJ0) < 1e-15);
        QVERIFY(posturelab::serpenoidEndPoint(*lambda, ell).norm() < 1e-15 * ell);
      }
    }
  }

  void neverNaNOnAGridOfTargets() {
    const double ell = 1.0;
    for (int i = -30; i <= 30; ++i)
      for (int j = -30; j <= 30; ++j)
        for (const double alpha0 : {-7.0, -1.0, 0.0, 0.5, 2.5, 10.0}) {
          const Eigen::Vector2d target(i / 29.0, j / 29.0);
          const auto lambda = posturelab::inverseKinematics(target, alpha0, ell, IkBranch::Minus);
          if (lambda.ok()) QVERIFY(finitePosture(*lambda));
          else QVERIFY(!lambda.error().empty());
          const auto range = posturelab::reachableAlpha0(target, ell);
          if (range.ok()) QVERIFY(std::isfinite(range->lo) && std::isfinite(range->hi));
        }
  }

  void tipExactHitsTheTarget_data() {
    QTest::addColumn<int>("links");
    QTest::newRow("2") << 2;
    QTest::newRow("3") << 3;
    QTest::newRow("10") << 10;
    QTest::newRow("1000") << 1000;
  }
  void tipExactHitsTheTarget() {
    QFETCH(int, links);
    const double ell = 1.0;
    const posturelab::PostureJacobian map(links, ell / links);
    std::mt19937 random(static_cast<unsigned>(links));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
      const double d = ell * (0.1 + 0.8 * unit(random));
      const double direction = 2.0 * std::numbers::pi * unit(random);
      const Eigen::Vector2d target = d * Eigen::Vector2d(std::cos(direction), std::sin(direction));
      const auto range = posturelab::reachableAlpha0(target, ell);
      const double alpha0 = range->lo + (range->hi - range->lo) * (0.1 + 0.8 * unit(random));
      const auto solution = posturelab::inverseKinematicsTipExact(map, target, alpha0,
                                                                  trial % 2 ? IkBranch::Plus : IkBranch::Minus);
      QVERIFY2(solution.ok(), solution.error().c_str());
      const Eigen::Vector2d tip = posturelab::tipPosition(map.linkLengths(), map.jointAngles(solution->posture));
      QVERIFY((tip - target).norm() <= kTipExactTolerance * ell);
      QVERIFY(solution->tipError <= kTipExactTolerance * ell);
      QCOMPARE(solution->posture[2], alpha0);
      QVERIFY(std::abs(solution->postureShift - (solution->posture - solution->closedForm).head<2>().norm()) < 1e-15);
      if (links >= 10) QVERIFY(solution->iterations <= 10);
    }
  }

  void tipExactSingleLinkIsRefusedUnlessOnTheCircle() {
    // One link: q1 = 2·a2 + α0 and the tip is always ℓ from the base; inside the disc no
    // posture reaches the target, so the refinement must refuse rather than return a miss.
    const posturelab::PostureJacobian map(1, 0.5);
    const auto refused = posturelab::inverseKinematicsTipExact(map, {0.2, 0.1}, 0.4);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().find("did not converge") != std::string::npos, refused.error().c_str());
    const double direction = -0.3;
    const Eigen::Vector2d onCircle = 0.5 * Eigen::Vector2d(std::cos(direction), std::sin(direction));
    const auto reached = posturelab::inverseKinematicsTipExact(map, onCircle, direction);
    QVERIFY2(reached.ok(), reached.error().c_str());
    QVERIFY(reached->tipError <= kTipExactTolerance * 0.5);
  }

  void tipExactRefusesWhatTheClosedFormRefuses() {
    const posturelab::PostureJacobian map(10, 0.08);
    QVERIFY(!posturelab::inverseKinematicsTipExact(map, {1.0, 0.0}, 0.0).ok());
    QVERIFY(!posturelab::inverseKinematicsTipExact(map, {0.5, 0.0}, 3.0).ok());
  }
};

QTEST_APPLESS_MAIN(TestInverseKinematics)
#include "test_inverse_kinematics.moc"
