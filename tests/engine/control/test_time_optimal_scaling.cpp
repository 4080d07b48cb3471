// SPDX-License-Identifier: GPL-3.0-or-later
// The time-optimal retimer (engine/control/time_optimal_scaling.hpp) against answers it does not
// compute itself: the closed-form bang-bang time of a one-link arm on a straight path; a
// brute-force phase-plane integration (Bobrow's forward/backward curves, fine steps, torque
// coefficients from FeedforwardTorque's μ and ν); the paper's bang-bang timing bisected on its
// duration with the existing TimeScaling (an upper bound); T ∝ 1/√f without gravity; gravity
// beyond the limit refused naming z, the joint and the torques.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include "posturelab/control/feedforward_torque.hpp"
#include "posturelab/control/time_optimal_scaling.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

namespace {

/// The paper scene with a torque limit on every joint [N·m] (and gravity g [m/s²]).
Scene limitedPaperScene(double limit, double gravity = 0.0) {
  Scene scene = Scene::paperDefaults();
  scene.arm.torqueLimit = limit;
  scene.arm.definition.gravity = gravity;
  return scene;
}

/// max |τ_ff,i| / F_i of the bang-bang profile of duration T, sampled at `samples` instants.
double bangBangPeakRatio(const Scene& scene, double T, double available, int samples) {
  Scene timed = scene;
  timed.timing.profile = TimingProfile::BangBang;
  timed.timing.duration = T;
  const DesiredTrajectory trajectory = makeDesiredTrajectory(timed);
  FeedforwardTorque feedforward(*timed.armModel(), trajectory);
  Eigen::VectorXd tau(timed.links());
  double peak = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const TimePoint p = trajectory.timing().evaluate(T * k / samples * (1 - 1e-12));
    feedforward.torque(p.z, p.zdot, p.zddot, tau);
    peak = std::max(peak, tau.cwiseAbs().maxCoeff() / available);
  }
  return peak;
}

/// Bobrow's phase plane by brute force: with a, b, c from FeedforwardTorque (a = μ, c = ν(z, 0),
/// b = ν(z, 1) − c), the largest and smallest s̈ at (s, x = ṡ²) over all joints; the forward
/// curve from (0, 0) at the largest s̈ and the backward curve from (1, 0) at the smallest, on
/// `steps` steps in s, meet at the switch; T = ∫ ds/ṡ over both. Valid for a path whose optimum
/// has one switch (checked: the forward curve stays where some s̈ is feasible).
double phasePlaneDuration(const Scene& scene, double available, int steps, bool& oneSwitch) {
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  FeedforwardTorque feedforward(*scene.armModel(), trajectory);
  const int n = scene.links();
  Eigen::VectorXd a(n), c(n), b(n);
  // Largest (sign = +1) or smallest (−1) s̈ with |a u + b x + c| ≤ F for every joint.
  auto extreme = [&](double s, double x, double sign, bool& feasible) {
    feedforward.mu(s, a);
    feedforward.nu(s, 0.0, c);
    feedforward.nu(s, 1.0, b);
    b -= c;
    double hi = 1e300, lo = -1e300;
    for (int i = 0; i < n; ++i) {
      if (std::abs(a[i]) < 1e-14) continue;
      const double u1 = (available - b[i] * x - c[i]) / a[i], u2 = (-available - b[i] * x - c[i]) / a[i];
      hi = std::min(hi, std::max(u1, u2));
      lo = std::max(lo, std::min(u1, u2));
    }
    feasible = lo <= hi + 1e-9 * std::abs(hi);
    return sign > 0 ? hi : lo;
  };
  const double ds = 1.0 / steps;
  std::vector<double> forward(steps + 1, 0.0), backward(steps + 1, 0.0);
  oneSwitch = true;
  bool feasible = true;
  for (int k = 0; k < steps; ++k) {  // midpoint (RK2) steps of dx/ds = 2u
    const double s = k * ds;
    const double u1 = extreme(s, forward[k], 1.0, feasible);
    const double u2 = extreme(s + 0.5 * ds, forward[k] + ds * u1, 1.0, feasible);
    forward[k + 1] = std::max(0.0, forward[k] + 2.0 * ds * u2);
  }
  for (int k = steps; k > 0; --k) {
    const double s = k * ds;
    const double u1 = extreme(s, backward[k], -1.0, feasible);
    const double u2 = extreme(s - 0.5 * ds, backward[k] - ds * u1, -1.0, feasible);
    backward[k - 1] = std::max(0.0, backward[k] - 2.0 * ds * u2);
  }
  double T = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double x0 = std::min(forward[k], backward[k]), x1 = std::min(forward[k + 1], backward[k + 1]);
    if (forward[k] <= backward[k]) {
      extreme(k * ds, forward[k], 1.0, feasible);
      oneSwitch = oneSwitch && feasible;
    }
    T += 2.0 * ds / (std::sqrt(x0) + std::sqrt(x1));
  }
  return T;
}

}  // namespace

class TestTimeOptimalScaling : public QObject {
  Q_OBJECT
 private slots:
  void oneLinkStraightPathIsClosedFormBangBang() {
    // One link, no gravity, a straight path: τ = I_joint·q′·s̈, so s̈ = ±F/(I_joint·|q′|) and the
    // optimum is bang-bang with T = 2·√(I_joint·|q′| / F).
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links.resize(1);
    scene.path.interpolation = PathInterpolation::Linear;
    scene.path.waypoints = {Posture(0.0, 0.0, 0.0), Posture(0.0, 0.0, 1.0)};
    scene.arm.torqueLimit = 0.01;
    scene.obstacles.clear();
    const auto model = scene.armModel();
    QVERIFY(model);
    const double inertia = model->jointInertias()[0];
    const Eigen::VectorXd dq = PostureJacobian(scene.linkLengths()).jacobian() * Posture(0.0, 0.0, 1.0);
    const double exact = 2.0 * std::sqrt(inertia * std::abs(dq[0]) / 0.01);
    for (int grid : {10, 1000}) {
      const auto timed = retimeScene(scene, grid);
      QVERIFY2(timed, timed.error().c_str());
      QVERIFY2(std::abs(timed->duration / exact - 1.0) < 1e-9, qPrintable(QString::number(timed->duration)));
      // The bang-bang of the same limits is the same timing here.
      QVERIFY(std::abs(timed->bangBangDuration / exact - 1.0) < 1e-9);
    }
  }

  void matchesBruteForcePhasePlane() {
    // Paper arm with gravity on the straight path between the paper path's first and last
    // waypoints (one switch): the grid answer within 0.5 % of the integrated phase plane, and
    // closer on a finer grid.
    const double limit = 0.3, gravity = 0.1;
    Scene scene = limitedPaperScene(limit, gravity);
    scene.path.waypoints = {scene.path.waypoints.front(), scene.path.waypoints.back()};
    bool oneSwitch = false;
    const double reference = phasePlaneDuration(scene, limit, 20000, oneSwitch);
    QVERIFY2(oneSwitch, "the reference assumes a single switch");
    double previous = 1e300;
    for (int grid : {100, 300, 1000, 3000}) {
      const auto timed = retimeScene(scene, grid);
      QVERIFY2(timed, timed.error().c_str());
      const double error = std::abs(timed->duration / reference - 1.0);
      qInfo("grid %d: T = %.6f s, reference %.6f s, relative difference %.2e", grid, timed->duration, reference, error);
      QVERIFY(error < previous);
      previous = error;
      if (grid >= 1000) QVERIFY(error < 0.005);
    }
  }

  void bangBangBisectionIsAnUpperBound() {
    // The shortest paper bang-bang timing within f·limit, bisected on T with the existing
    // TimeScaling and FeedforwardTorque sampled densely in t, is never faster than the optimum.
    const double limit = 0.3, f = 0.8;
    Scene scene = limitedPaperScene(limit, 0.1);
    scene.timing.torqueFraction = f;
    const auto timed = retimeScene(scene, 1000);
    QVERIFY2(timed, timed.error().c_str());
    double lo = 0.01, hi = 100.0;
    QVERIFY(bangBangPeakRatio(scene, hi, f * limit, 4000) <= 1.0);
    for (int i = 0; i < 50; ++i) {
      const double mid = std::sqrt(lo * hi);
      (bangBangPeakRatio(scene, mid, f * limit, 4000) <= 1.0 ? hi : lo) = mid;
    }
    qInfo("time-optimal T = %.4f s, bang-bang by bisection %.4f s (retimer's own bang-bang %.4f s)",
          timed->duration, hi, timed->bangBangDuration);
    QVERIFY(timed->duration < hi);
    // The retimer's bang-bang duration (checked on its grid) agrees with the bisection.
    QVERIFY(std::abs(timed->bangBangDuration / hi - 1.0) < 0.005);
  }

  void withoutGravityDurationScalesAsInverseSqrtOfFraction() {
    Scene scene = limitedPaperScene(0.05);
    const auto full = retimeScene(scene, 1000, 1.0);
    QVERIFY2(full, full.error().c_str());
    for (double f : {0.8, 0.25, 0.01}) {
      const auto part = retimeScene(scene, 1000, f);
      QVERIFY2(part, part.error().c_str());
      QVERIFY2(std::abs(part->duration * std::sqrt(f) / full->duration - 1.0) < 1e-12,
               qPrintable(QString::number(part->duration * std::sqrt(f) / full->duration - 1.0)));
    }
  }

  void speedLimitAloneBindsAtThatSpeed() {
    // Only a speed limit: the fastest timing runs each stretch at the largest ṡ it allows, so
    // the largest joint speed of the timing is the limit.
    Scene scene = Scene::paperDefaults();
    scene.arm.speedLimit = 0.3;
    const auto timed = retimeScene(scene, 1000);
    QVERIFY2(timed, timed.error().c_str());
    QVERIFY(!timed->limiting.empty());
    QVERIFY(timed->limiting.front().kind == LimitKind::Speed);
    // ż at the end is 0 (rest to rest), and T is finite and positive.
    QVERIFY(timed->duration > 0.0 && std::isfinite(timed->duration));
    QCOMPARE(timed->timing->speeds().back(), 0.0);
  }

  void gravityBeyondTheLimitIsRefusedNamingTheJoint() {
    Scene scene = limitedPaperScene(0.05, 9.81);
    scene.timing.torqueFraction = 0.8;
    const auto timed = retimeScene(scene, 1000);
    QVERIFY(!timed);
    QVERIFY(timed.errorKind() == FailureKind::Infeasible);
    const std::string& message = timed.error();
    QVERIFY2(message.find("at z = 0 joint 1 needs ") == 0, message.c_str());
    QVERIFY2(message.find("N*m to hold the arm against gravity; 0.8 x 0.05 N*m is available") != std::string::npos,
             message.c_str());
  }

  void gridOutsideItsRangeIsRefused() {
    const Scene scene = limitedPaperScene(0.05);
    QVERIFY(!retimeScene(scene, 1));
    QVERIFY(!retimeScene(scene, kMaxRetimeGrid + 1));
    // Work that would take minutes is refused up front, naming the grid.
    Scene big = scene;
    big.arm.definition.links.resize(1000, big.arm.definition.links.front());
    const auto refused = retimeScene(big, 1000);
    QVERIFY(!refused);
    QVERIFY(refused.errorKind() == FailureKind::Memory);
    QVERIFY2(refused.error().find("grid: ") == 0, refused.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TestTimeOptimalScaling)
#include "test_time_optimal_scaling.moc"
