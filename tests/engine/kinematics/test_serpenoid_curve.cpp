// SPDX-License-Identifier: GPL-3.0-or-later
// The serpenoid curve (paper eqs 1–4) against quadrature and finite differences.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "posturelab/kinematics/serpenoid_curve.hpp"

using posturelab::Posture;

namespace {

/// Closed-form end point vs quadrature [m], relative to ℓ.
constexpr double kEndPointTolerance = 1e-10;
/// Central-difference step [m] and tolerance of dα/ds against κ [1/m], relative to the scale 2πA/ℓ.
constexpr double kDifferenceStep = 1e-5;
constexpr double kCurvatureTolerance = 1e-7;

/// An independent reference: ∫_0^s (cos α, sin α) with α written out here from (2), using
/// Boost's 61-point Gauss–Kronrod rule, adaptive.
Eigen::Vector2d referencePoint(const Posture& lambda, double ell, double s) {
  const auto alpha = [&](double u) {
    const double w = 2.0 * std::numbers::pi / ell;
    return lambda[2] + lambda[0] * std::sin(w * u) - lambda[1] * std::cos(w * u) + lambda[1];
  };
  using Rule = boost::math::quadrature::gauss_kronrod<double, 61>;
  return {Rule::integrate([&](double u) { return std::cos(alpha(u)); }, 0.0, s, 12, 1e-12),
          Rule::integrate([&](double u) { return std::sin(alpha(u)); }, 0.0, s, 12, 1e-12)};
}

}  // namespace

class TestSerpenoidCurve : public QObject {
  Q_OBJECT
 private slots:
  void endPointClosedFormMatchesQuadrature() {
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> coefficient(-4.0, 4.0), angle(-3.0, 3.0), length(0.1, 10.0);
    for (int trial = 0; trial < 300; ++trial) {
      const Posture lambda(coefficient(random), coefficient(random), angle(random));
      const double ell = length(random);
      const Eigen::Vector2d closed = posturelab::serpenoidEndPoint(lambda, ell);
      const Eigen::Vector2d reference = referencePoint(lambda, ell, ell);
      const double error = (closed - reference).norm() / ell;
      QVERIFY2(error < kEndPointTolerance, qPrintable(QString("trial %1: error %2").arg(trial).arg(error)));
      const Eigen::Vector2d byEngine = posturelab::serpenoidPointAt(lambda, ell, ell);
      QVERIFY((byEngine - closed).norm() / ell < kEndPointTolerance);
    }
  }

  void straightReferencePostureLiesOnX() {
    const Eigen::Vector2d end = posturelab::serpenoidEndPoint(Posture::Zero(), 3.5);
    QCOMPARE(end.x(), 3.5);
    QCOMPARE_EQ(end.y(), 0.0);
    const Eigen::Vector2d half = posturelab::serpenoidPointAt(Posture::Zero(), 3.5, 1.75);
    QVERIFY(std::abs(half.x() - 1.75) < 1e-14 && std::abs(half.y()) < 1e-14);
  }

  void curvatureIsDerivativeOfInclination() {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coefficient(-3.0, 3.0), unit(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
      const Posture lambda(coefficient(random), coefficient(random), coefficient(random));
      const double ell = 0.5 + 3.0 * unit(random);
      const double s = ell * unit(random);
      const double h = kDifferenceStep * ell;
      const double difference = (posturelab::serpenoidInclination(lambda, ell, s + h) -
                                 posturelab::serpenoidInclination(lambda, ell, s - h)) / (2.0 * h);
      const double scale = 2.0 * std::numbers::pi / ell * (1.0 + lambda.head<2>().norm());
      QVERIFY(std::abs(difference - posturelab::serpenoidCurvature(lambda, ell, s)) < kCurvatureTolerance * scale);
    }
  }

  void inclinationStartsAtAlpha0() {
    const Posture lambda(0.7, -1.1, 0.4);
    QCOMPARE(posturelab::serpenoidInclination(lambda, 2.0, 0.0), 0.4);
    QVERIFY(std::abs(posturelab::serpenoidInclination(lambda, 2.0, 2.0) - 0.4) < 1e-14);
  }

  void samplesFollowQuadratureFromBaseToEnd() {
    const Posture lambda(1.3, -0.8, 0.2);
    const double ell = 2.0;
    const int count = 101;
    const auto points = posturelab::sampleSerpenoid(lambda, ell, count);
    QCOMPARE(static_cast<int>(points.size()), count);
    QCOMPARE(points.front(), Eigen::Vector2d(0.0, 0.0));
    for (int k = 0; k < count; k += 10) {
      const double s = ell * k / (count - 1);
      QVERIFY((points[static_cast<std::size_t>(k)] - referencePoint(lambda, ell, s)).norm() < kEndPointTolerance * ell);
    }
    QVERIFY((points.back() - posturelab::serpenoidEndPoint(lambda, ell)).norm() < kEndPointTolerance * ell);
  }

  void samplesOfAStronglyCurledPostureStillEndAtTheClosedForm() {
    // Amplitudes at the scene bound (1e3 rad): each of 64 pieces oscillates ~16 times; the
    // bounded-depth pieces still add up to the closed-form end point (3)(4) to drawing accuracy.
    const Posture lambda(1e3, -7e2, 0.3);
    const double ell = 0.8;
    const auto points = posturelab::sampleSerpenoid(lambda, ell, 64);
    QCOMPARE(static_cast<int>(points.size()), 64);
    QVERIFY2((points.back() - posturelab::serpenoidEndPoint(lambda, ell)).norm() < 1e-6 * ell,
             qPrintable(QString::number((points.back() - posturelab::serpenoidEndPoint(lambda, ell)).norm())));
  }
};

QTEST_APPLESS_MAIN(TestSerpenoidCurve)
#include "test_serpenoid_curve.moc"
