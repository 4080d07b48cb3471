// SPDX-License-Identifier: GPL-3.0-or-later
// q̇_d and q̈_d of (11) against central finite differences of q_d(t) and q̇_d(t).
#include <QtTest/QtTest>

#include <cmath>

#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

class TestDesiredTrajectory : public QObject {
  Q_OBJECT

 private slots:
  void derivativesMatchFiniteDifferences_data() {
    QTest::addColumn<int>("interpolation");
    QTest::addColumn<int>("profile");
    QTest::newRow("spline bang-bang") << int(PathInterpolation::CubicSpline) << int(TimingProfile::BangBang);
    QTest::newRow("spline quintic") << int(PathInterpolation::CubicSpline) << int(TimingProfile::Quintic);
    QTest::newRow("spline trapezoidal") << int(PathInterpolation::CubicSpline) << int(TimingProfile::Trapezoidal);
  }

  void derivativesMatchFiniteDifferences() {
    QFETCH(int, interpolation);
    QFETCH(int, profile);
    Scene scene = Scene::paperDefaults();
    scene.path.interpolation = static_cast<PathInterpolation>(interpolation);
    scene.timing.profile = static_cast<TimingProfile>(profile);
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    const int n = trajectory.links();
    // Central differences, O(h²) truncation + O(ε/h) round-off: 1e-7 of the scale is ample.
    constexpr double kStep = 1e-5;  // [s]
    constexpr double kFiniteDifferenceTolerance = 1e-7;
    DesiredState at(n), before(n), after(n);
    // Times away from the profile's switching instants (0, T/4, T/2, 3T/4, T), where z̈ jumps.
    for (double t : {0.37, 1.3, 2.71, 3.3, 4.6, 5.55, 6.9, 7.4}) {
      trajectory.evaluate(t, at);
      trajectory.evaluate(t - kStep, before);
      trajectory.evaluate(t + kStep, after);
      const Eigen::VectorXd velocity = (after.q - before.q) / (2 * kStep);
      const Eigen::VectorXd acceleration = (after.qd - before.qd) / (2 * kStep);
      const double scaleV = 1.0 + at.qd.cwiseAbs().maxCoeff();
      const double scaleA = 1.0 + at.qdd.cwiseAbs().maxCoeff();
      QVERIFY2((velocity - at.qd).cwiseAbs().maxCoeff() < kFiniteDifferenceTolerance * scaleV,
               qPrintable(QString("q̇_d at t = %1").arg(t)));
      QVERIFY2((acceleration - at.qdd).cwiseAbs().maxCoeff() < kFiniteDifferenceTolerance * scaleA,
               qPrintable(QString("q̈_d at t = %1").arg(t)));
    }
  }

  void postureAndTipAreOnThePath() {
    const Scene scene = Scene::paperDefaults();
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    DesiredState state(trajectory.links());
    trajectory.evaluate(3.0, state);
    const Posture eta = trajectory.path().eta(state.z);
    QCOMPARE(state.lambda, eta);
    const Eigen::VectorXd q = trajectory.postureMap().jacobian() * eta;
    QVERIFY((state.q - q).cwiseAbs().maxCoeff() < 1e-15);
    const Eigen::Vector2d tip = tipPosition(trajectory.postureMap().linkLengths(), q, scene.arm.base);
    QVERIFY((state.tip - tip).norm() < 1e-15);
    // At the ends the arm is at rest on the first and last waypoint.
    trajectory.evaluate(0.0, state);
    QVERIFY((state.lambda - scene.path.waypoints.front()).norm() < 1e-12);
    QVERIFY(state.qd.isZero(0.0));
    trajectory.evaluate(scene.timing.duration, state);
    QVERIFY((state.lambda - scene.path.waypoints.back()).norm() < 1e-12);
    QVERIFY(state.qd.isZero(0.0));
  }
};

QTEST_APPLESS_MAIN(TestDesiredTrajectory)
#include "test_desired_trajectory.moc"
