// SPDX-License-Identifier: GPL-3.0-or-later
// Forward kinematics of the planar arm; the discrete tip against the serpenoid end point.
#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>

#include <boost/math/special_functions/bessel.hpp>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"

using posturelab::Posture;

namespace {

constexpr double kClosedFormTolerance = 1e-15;
constexpr double kDifferenceStep = 1e-6;
constexpr double kJacobianTolerance = 1e-8;

/// Over a grid |a1|, |a2| ≤ 1.5 (step 0.25), α0 = 0: the largest |discrete tip − curve end| [m],
/// the share of postures within 1e-6 m, and whether every posture obeys the aliasing bound.
/// The tip is Σ L·(cos α(s_i), sin α(s_i)) at link midpoints s_i: the midpoint rule for the
/// end-point integral over one period of α. With e^{iA·sin u} = Σ_k J_k(A)·e^{iku}, the rule's
/// error is ℓ·|Σ_{j≠0} (−1)^j·J_{jn}(A)·e^{…}| ≤ 2ℓ·Σ_{j≥1} |J_{jn}(A)|: exponential in n.
struct TipErrorSurvey {
  double worst = 0.0;
  double withinMicrometre = 0.0;
  bool boundHolds = true;
};

TipErrorSurvey surveyTipError(int links, double linkLength) {
  const posturelab::PostureJacobian map(links, linkLength);
  const double ell = map.curveLength();
  TipErrorSurvey survey;
  int count = 0, within = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      const Posture lambda(0.25 * i, 0.25 * j, 0.0);
      const Eigen::Vector2d tip = posturelab::tipPosition(map.linkLengths(), map.jointAngles(lambda));
      const double error = (tip - posturelab::serpenoidEndPoint(lambda, ell)).norm();
      double bound = 0.0;
      for (int k = 1; k <= 8; ++k) bound += 2.0 * ell * std::abs(boost::math::cyl_bessel_j(k * links, lambda.head<2>().norm()));
      survey.boundHolds = survey.boundHolds && error <= bound * (1.0 + 1e-9) + 1e-14 * ell;
      survey.worst = std::max(survey.worst, error);
      ++count;
      if (error < 1e-6) ++within;
    }
  survey.withinMicrometre = static_cast<double>(within) / count;
  return survey;
}

}  // namespace

class TestForwardKinematics : public QObject {
  Q_OBJECT
 private slots:
  void twoLinkClosedForm() {
    const Eigen::Vector2d lengths(0.3, 0.5);
    const Eigen::Vector2d q(0.4, -1.1);
    Eigen::Matrix2Xd joints;
    posturelab::jointPositions(lengths, q, Eigen::Vector2d(1.0, 2.0), joints);
    QCOMPARE(joints.cols(), 3);
    QCOMPARE(joints.col(0), Eigen::Vector2d(1.0, 2.0));
    const Eigen::Vector2d elbow(1.0 + 0.3 * std::cos(0.4), 2.0 + 0.3 * std::sin(0.4));
    const Eigen::Vector2d tip = elbow + 0.5 * Eigen::Vector2d(std::cos(-0.7), std::sin(-0.7));
    QVERIFY((joints.col(1) - elbow).norm() < kClosedFormTolerance * 4);
    QVERIFY((joints.col(2) - tip).norm() < kClosedFormTolerance * 4);
    QVERIFY((posturelab::tipPosition(lengths, q, Eigen::Vector2d(1.0, 2.0)) - tip).norm() < kClosedFormTolerance * 4);
  }

  void threeLinkStraightAndFolded() {
    const Eigen::Vector3d lengths(1.0, 2.0, 3.0);
    QCOMPARE(posturelab::tipPosition(lengths, Eigen::Vector3d::Zero()), Eigen::Vector2d(6.0, 0.0));
    const Eigen::Vector2d folded = posturelab::tipPosition(lengths, Eigen::Vector3d(std::numbers::pi / 2, std::numbers::pi / 2, 0.0));
    QVERIFY((folded - Eigen::Vector2d(-5.0, 1.0)).norm() < 1e-15 * 8);
  }

  void tipJacobianMatchesFiniteDifferences() {
    for (const int n : {1, 2, 7, 50, 2000}) {
      const Eigen::VectorXd lengths = Eigen::VectorXd::LinSpaced(n, 0.5, 1.5) / n;
      const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.8, 0.9).array().sin() * (3.0 / n + 0.1);
      const Eigen::Matrix2Xd jacobian = posturelab::tipJacobian(lengths, q);
      for (int j = 0; j < n; j += std::max(1, n / 17)) {
        Eigen::VectorXd plus = q, minus = q;
        plus[j] += kDifferenceStep;
        minus[j] -= kDifferenceStep;
        const Eigen::Vector2d column =
            (posturelab::tipPosition(lengths, plus) - posturelab::tipPosition(lengths, minus)) / (2.0 * kDifferenceStep);
        QVERIFY((column - jacobian.col(j)).norm() < kJacobianTolerance);
      }
    }
  }

  void discreteTipVersusCurveEnd() {
    // The paper (section 2) says the 7-link arm of 0.5 m links is within 1e-6 of the curve's
    // end point. Measured here over the grid of surveyTipError; it decays exponentially in n
    // (midpoint rule of a periodic integrand), bounded by 2ℓ·Σ_j |J_{jn}(A)|.
    qInfo("links  link [m]  max |tip - curve end| [m]  relative to l  share of grid < 1e-6 m");
    double previous = std::numeric_limits<double>::infinity();
    for (const int n : {3, 5, 7, 8, 10, 12, 14, 20}) {
      const double ell = 3.5;
      const TipErrorSurvey survey = surveyTipError(n, ell / n);
      qInfo("%5d  %8.4f  %25.3e  %13.3e  %6.1f %%", n, ell / n, survey.worst, survey.worst / ell,
            100.0 * survey.withinMicrometre);
      QVERIFY(survey.boundHolds);
      QVERIFY(survey.worst > 0.0 && survey.worst < previous);
      previous = survey.worst;
    }
    const TipErrorSurvey paperScene = surveyTipError(10, 0.08);
    qInfo("paper scene, 10 links of 0.08 m: max |tip - curve end| = %.3e m (%.3e of l)", paperScene.worst,
          paperScene.worst / 0.8);
    QVERIFY(paperScene.boundHolds);
  }
};

QTEST_APPLESS_MAIN(TestForwardKinematics)
#include "test_forward_kinematics.moc"
