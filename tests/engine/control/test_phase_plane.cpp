// SPDX-License-Identifier: GPL-3.0-or-later
// The phase plane of the time-optimal retiming (PhasePlane in engine/control/
// time_optimal_scaling.hpp) on the paper-motors scene: the profile ż(z) stays under the
// maximum-velocity curve at every grid point and touches it (the optimum rides the boundary
// where it is not bang-bang between switches); the boundary itself checked from the dynamics at
// a few grid points with τ = a·z̈ + b·ż² + c evaluated here (a, b, c from FeedforwardTorque,
// not from the retimer): just above it no z̈ keeps every joint within f·τ_max, just under it one
// does.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>

#include "posturelab/control/feedforward_torque.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

namespace {

Scene paperMotors() {
  auto file = readSceneFile(POSTURELAB_SCENES_DIR "/paper-motors.json");
  if (!file) qFatal("%s", file.error().c_str());
  return file->scene;
}

/// Whether some z̈ keeps |τ_i(z, ż, z̈)| ≤ F_i for every joint i, τ = a z̈ + b ż² + c with
/// a = τ(z, 0, 1) − c, b = τ(z, 1, 0) − c, c = τ(z, 0, 0): the intersection of the joints'
/// intervals of z̈.
bool someAccelerationFits(FeedforwardTorque& feedforward, int n, double z, double zdot, const Eigen::VectorXd& F) {
  Eigen::VectorXd c(n), a(n), b(n), tau(n);
  feedforward.torque(z, 0.0, 0.0, c);
  feedforward.torque(z, 0.0, 1.0, tau);
  a = tau - c;
  feedforward.torque(z, 1.0, 0.0, tau);
  b = tau - c;
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double rest = b[i] * zdot * zdot + c[i];  // a u + rest ∈ [−F, F]
    if (a[i] == 0.0) {
      if (std::abs(rest) > F[i]) return false;
      continue;
    }
    const double u1 = (-F[i] - rest) / a[i], u2 = (F[i] - rest) / a[i];
    low = std::max(low, std::min(u1, u2));
    high = std::min(high, std::max(u1, u2));
  }
  return low <= high;
}

}  // namespace

class TestPhasePlane : public QObject {
  Q_OBJECT

 private slots:
  void profileRidesUnderTheBoundaryAndTouchesIt() {
    const Scene scene = paperMotors();
    const auto timed = retimeScene(scene, 1000, std::nullopt, RetimeDetail::WithPhasePlane);
    QVERIFY2(timed, timed.error().c_str());
    const PhasePlane& plane = timed->phasePlane;
    QCOMPARE(plane.z.size(), std::size_t{1001});
    QCOMPARE(plane.profile.size(), plane.z.size());
    QCOMPARE(plane.maximumVelocity.size(), plane.z.size());
    QCOMPARE(plane.controllable.size(), plane.z.size());
    double closest = 0.0;
    for (std::size_t k = 0; k < plane.z.size(); ++k) {
      const double mvc = plane.maximumVelocity[k];
      QVERIFY2(plane.profile[k] <= plane.controllable[k] * (1 + 1e-9) + 1e-12, qPrintable(QString::number(k)));
      QVERIFY2(plane.controllable[k] <= mvc * (1 + 1e-9) + 1e-12, qPrintable(QString::number(k)));
      if (std::isfinite(mvc) && mvc > 0.0) closest = std::max(closest, plane.profile[k] / mvc);
    }
    // Touches the boundary somewhere (within the grid's resolution).
    QVERIFY2(closest > 0.995, qPrintable(QString::number(closest, 'g', 8)));
    // At rest at both ends; the profile is the timing's own speeds.
    QCOMPARE(plane.profile.front(), 0.0);
    QCOMPARE(plane.profile.back(), 0.0);
    QCOMPARE(plane.profile, timed->timing->speeds());
  }

  void boundaryMatchesTheDynamics() {
    const Scene scene = paperMotors();
    const auto timed = retimeScene(scene, 1000, std::nullopt, RetimeDetail::WithPhasePlane);
    QVERIFY2(timed, timed.error().c_str());
    const PhasePlane& plane = timed->phasePlane;
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    FeedforwardTorque feedforward(*scene.armModel(), trajectory);
    const int n = scene.links();
    const auto limits = scene.torqueLimits();
    QVERIFY(limits && *limits);
    const Eigen::VectorXd F = scene.timing.torqueFraction * **limits;
    int checked = 0;
    for (const std::size_t k : {std::size_t{50}, std::size_t{250}, std::size_t{500}, std::size_t{750}, std::size_t{950}}) {
      const double mvc = plane.maximumVelocity[k];
      if (!std::isfinite(mvc)) continue;
      ++checked;
      const double z = plane.z[k];
      QVERIFY2(!someAccelerationFits(feedforward, n, z, 1.01 * mvc, F), qPrintable(QString("above at z = %1").arg(z)));
      QVERIFY2(someAccelerationFits(feedforward, n, z, 0.99 * mvc, F), qPrintable(QString("under at z = %1").arg(z)));
    }
    QVERIFY(checked >= 3);
  }

  void plainRetimingHasNoPhasePlane() {
    const auto timed = retimeScene(paperMotors(), 200);
    QVERIFY2(timed, timed.error().c_str());
    QVERIFY(timed->phasePlane.z.empty());
  }
};

QTEST_GUILESS_MAIN(TestPhasePlane)
#include "test_phase_plane.moc"
