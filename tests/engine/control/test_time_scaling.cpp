// SPDX-License-Identifier: GPL-3.0-or-later
#include <QtTest>

#include <cmath>

#include "posturelab/control/time_scaling.hpp"

using namespace posturelab;

namespace {

/// Central differences of a smooth function with step h have error O(h²·f‴): 1e-5 for h = 1e-4.
constexpr double kDifferenceStep = 1e-5;
constexpr double kDifferenceTolerance = 1e-6;
constexpr double kExact = 1e-14;

const TimingProfile kProfiles[] = {TimingProfile::BangBang, TimingProfile::Trapezoidal, TimingProfile::Quintic};

/// Points where z̈ jumps (finite differences of ż are not taken across them).
bool nearSwitch(const TimeScaling& s, double t, double h) {
  const double T = s.duration();
  double switches[3] = {0.0, T, T};
  if (s.profile() == TimingProfile::BangBang) switches[2] = T / 2;
  if (s.profile() == TimingProfile::Trapezoidal) {
    switches[1] = s.accelFraction() * T;
    switches[2] = (1 - s.accelFraction()) * T;
  }
  for (double w : switches)
    if (std::abs(t - w) < 2 * h) return true;
  return std::abs(t) < 2 * h || std::abs(t - T) < 2 * h;
}

}  // namespace

class TestTimeScaling : public QObject {
  Q_OBJECT
 private slots:
  void endpoints() {
    for (TimingProfile profile : kProfiles) {
      for (double T : {0.5, 8.0}) {
        const TimeScaling s(profile, T);
        QCOMPARE_EQ(s.z(0.0), 0.0);
        QCOMPARE_EQ(s.zdot(0.0), 0.0);
        QCOMPARE(s.z(T), 1.0);
        QCOMPARE_EQ(s.zdot(T), 0.0);
        QCOMPARE_EQ(s.zddot(T), 0.0);
        // Just before the end: z → 1 and ż → 0 continuously.
        QVERIFY(std::abs(s.z(T * (1 - 1e-9)) - 1.0) < 1e-12);
        QVERIFY(std::abs(s.zdot(T * (1 - 1e-9))) < 1e-7);
        // Clamped outside [0, T].
        QCOMPARE_EQ(s.z(-1.0), 0.0);
        QCOMPARE_EQ(s.zdot(-1.0), 0.0);
        QCOMPARE(s.z(T + 3.0), 1.0);
        QCOMPARE_EQ(s.zdot(T + 3.0), 0.0);
        QCOMPARE_EQ(s.zddot(T + 3.0), 0.0);
      }
    }
  }

  void derivativesMatchFiniteDifferences() {
    for (TimingProfile profile : kProfiles) {
      const double T = 8.0;
      const TimeScaling s(profile, T);
      const double h = kDifferenceStep * T;
      for (int k = 1; k < 400; ++k) {
        const double t = T * k / 400.0;
        // Across a jump of z̈ the central difference of z is off by O(h·Δz̈): skip those points.
        if (nearSwitch(s, t, h)) continue;
        const double zdotFd = (s.z(t + h) - s.z(t - h)) / (2 * h);
        QVERIFY2(std::abs(zdotFd - s.zdot(t)) < kDifferenceTolerance,
                 qPrintable(QString("profile %1 t %2").arg(int(profile)).arg(t)));
        const double zddotFd = (s.zdot(t + h) - s.zdot(t - h)) / (2 * h);
        QVERIFY2(std::abs(zddotFd - s.zddot(t)) < kDifferenceTolerance,
                 qPrintable(QString("profile %1 t %2").arg(int(profile)).arg(t)));
      }
    }
  }

  void speedIntegratesToOne() {
    // ∫₀ᵀ ż dt = z(T) − z(0) = 1, by composite Simpson's rule (independent of z(t)).
    for (TimingProfile profile : kProfiles) {
      const double T = 3.0;
      const TimeScaling s(profile, T);
      const int m = 20000;
      double sum = 0.0;
      for (int k = 0; k <= m; ++k) {
        const double w = (k == 0 || k == m) ? 1 : (k % 2 ? 4 : 2);
        sum += w * s.zdot(std::min(T * k / m, T * (1 - 1e-15)));
      }
      QVERIFY(std::abs(sum * T / m / 3.0 - 1.0) < 1e-8);
    }
  }

  void bangBangIsThePapers() {
    const double T = 8.0;
    const TimeScaling s(TimingProfile::BangBang, T);
    QCOMPARE(s.zddot(0.0), 4.0 / (T * T));
    QCOMPARE(s.zddot(T / 2 - 1e-9), 4.0 / (T * T));
    QCOMPARE(s.zddot(T / 2), -4.0 / (T * T));
    QCOMPARE(s.zddot(T - 1e-9), -4.0 / (T * T));
    QVERIFY(std::abs(s.z(T / 2) - 0.5) < kExact);
    QVERIFY(std::abs(s.zdot(T / 2) - 2.0 / T) < kExact);
    QCOMPARE(s.peakSpeed(), 2.0 / T);
    double peak = 0.0;
    for (int k = 0; k <= 1000; ++k) peak = std::max(peak, s.zdot(T * k / 1000.0));
    QVERIFY(std::abs(peak - 2.0 / T) < kExact);
  }

  void trapezoidalCruisesAndReducesToBangBang() {
    const double T = 6.0;
    const TimeScaling s(TimingProfile::Trapezoidal, T);
    QCOMPARE(s.accelFraction(), TimeScaling::kDefaultAccelFraction);
    const double v = 1.0 / (0.75 * T);
    QVERIFY(std::abs(s.zdot(T / 2) - v) < kExact);
    QCOMPARE_EQ(s.zddot(T / 2), 0.0);
    QVERIFY(std::abs(s.peakSpeed() - v) < kExact);
    // z is continuous across the switches at fT and (1 − f)T.
    for (double t : {0.25 * T, 0.75 * T}) QVERIFY(std::abs(s.z(t + 1e-12) - s.z(t - 1e-12)) < 1e-10);
    const TimeScaling half(TimingProfile::Trapezoidal, T, 0.5);
    const TimeScaling bang(TimingProfile::BangBang, T);
    for (int k = 0; k <= 100; ++k) {
      const double t = T * k / 100.0;
      QVERIFY(std::abs(half.z(t) - bang.z(t)) < kExact);
      QVERIFY(std::abs(half.zdot(t) - bang.zdot(t)) < kExact);
    }
  }

  void quinticHasQuietEnds() {
    const double T = 5.0;
    const TimeScaling s(TimingProfile::Quintic, T);
    QCOMPARE_EQ(s.zddot(0.0), 0.0);
    QVERIFY(std::abs(s.zddot(T * (1 - 1e-9))) < 1e-7);
    QVERIFY(std::abs(s.zdot(T / 2) - 15.0 / (8.0 * T)) < kExact);
    QVERIFY(std::abs(s.z(T / 2) - 0.5) < kExact);
  }

  void monotone() {
    for (TimingProfile profile : kProfiles) {
      const TimeScaling s(profile, 2.0);
      double previous = -1.0;
      for (int k = 0; k <= 1000; ++k) {
        const double z = s.z(2.0 * k / 1000.0);
        QVERIFY(z >= previous);
        QVERIFY(z >= 0.0 && z <= 1.0);
        previous = z;
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestTimeScaling)
#include "test_time_scaling.moc"
