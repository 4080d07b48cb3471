// SPDX-License-Identifier: GPL-3.0-or-later
#include <QtTest>

#include <cmath>
#include <random>

#include "posturelab/control/posture_path.hpp"

using namespace posturelab;

namespace {

constexpr double kExact = 1e-12;
/// Central difference step in z and its tolerance (error O(h²·η⁗) with η of order 1–100).
constexpr double kStep = 1e-5;
constexpr double kDifferenceTolerance = 1e-5;
/// Distance from a knot inside which the one-sided jump of η‴ would spoil η″ differences.
constexpr double kKnotMargin = 3 * kStep;

std::vector<Posture> randomWaypoints(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.2, 1.2);
  std::vector<Posture> waypoints;
  for (int k = 0; k < count; ++k) waypoints.emplace_back(value(random), value(random), value(random));
  return waypoints;
}

bool nearKnot(const PosturePath& path, double z) {
  for (double knot : path.knots())
    if (std::abs(z - knot) < kKnotMargin) return true;
  return false;
}

}  // namespace

class TestPosturePath : public QObject {
  Q_OBJECT
 private slots:
  void knotsAreNormalisedChordLength() {
    const auto w = randomWaypoints(6, 1);
    const PosturePath path(w, PathInterpolation::CubicSpline);
    QCOMPARE(path.knots().size(), w.size());
    double total = 0.0;
    for (std::size_t k = 1; k < w.size(); ++k) total += (w[k] - w[k - 1]).norm();
    double s = 0.0;
    for (std::size_t k = 1; k < w.size(); ++k) {
      s += (w[k] - w[k - 1]).norm();
      QVERIFY(std::abs(path.knots()[k] - s / total) < kExact);
    }
    QCOMPARE_EQ(path.knots().front(), 0.0);
    QCOMPARE(path.knots().back(), 1.0);
  }

  void interpolatesWaypoints() {
    for (auto interpolation : {PathInterpolation::CubicSpline, PathInterpolation::Linear}) {
      const auto w = randomWaypoints(7, 2);
      const PosturePath path(w, interpolation);
      for (std::size_t k = 0; k < w.size(); ++k)
        QVERIFY((path.eta(path.knots()[k]) - w[k]).norm() < kExact);
    }
  }

  void derivativesMatchFiniteDifferences() {
    const auto w = randomWaypoints(6, 3);
    const PosturePath path(w, PathInterpolation::CubicSpline);
    for (int i = 1; i < 500; ++i) {
      const double z = i / 500.0;
      const PathPoint p = path.evaluate(z);
      const Posture detaFd = (path.eta(z + kStep) - path.eta(z - kStep)) / (2 * kStep);
      const Posture ddetaFd = (path.deta(z + kStep) - path.deta(z - kStep)) / (2 * kStep);
      const double scale = 1.0 + p.deta.norm() + p.ddeta.norm();
      QVERIFY2((detaFd - p.deta).norm() < kDifferenceTolerance * scale, qPrintable(QString::number(z)));
      if (!nearKnot(path, z)) QVERIFY2((ddetaFd - p.ddeta).norm() < kDifferenceTolerance * scale, qPrintable(QString::number(z)));
    }
  }

  void piecesAreCubic() {
    // Within a segment η‴ is constant: third differences of η are equal everywhere in it.
    const auto w = randomWaypoints(5, 4);
    const PosturePath path(w, PathInterpolation::CubicSpline);
    const auto& z = path.knots();
    for (std::size_t k = 0; k + 1 < z.size(); ++k) {
      const double h = (z[k + 1] - z[k]) / 10.0;
      auto third = [&](double x) {
        return Posture(path.eta(x + 3 * h) - 3 * path.eta(x + 2 * h) + 3 * path.eta(x + h) - path.eta(x));
      };
      const Posture first = third(z[k]);
      for (int j = 1; j <= 6; ++j) QVERIFY((third(z[k] + j * h) - first).norm() < 1e-9);
    }
  }

  void isTwiceContinuouslyDifferentiable() {
    const auto w = randomWaypoints(6, 5);
    const PosturePath path(w, PathInterpolation::CubicSpline);
    const double e = 1e-10;
    for (std::size_t k = 1; k + 1 < path.knots().size(); ++k) {
      const double z = path.knots()[k];
      const PathPoint left = path.evaluate(z - e), right = path.evaluate(z + e);
      QVERIFY((left.eta - right.eta).norm() < 1e-8);
      QVERIFY((left.deta - right.deta).norm() < 1e-7);
      QVERIFY((left.ddeta - right.ddeta).norm() < 1e-6);
    }
  }

  void naturalEnds() {
    const auto w = randomWaypoints(5, 6);
    const PosturePath path(w, PathInterpolation::CubicSpline);
    QVERIFY(path.ddeta(0.0).norm() < kExact);
    QVERIFY(path.ddeta(1.0).norm() < kExact);
    QVERIFY(path.ddeta(0.0).norm() < kExact);
    // And not zero inside (the test above cannot pass trivially).
    QVERIFY(path.ddeta(0.5).norm() > 1e-3);
  }

  void collinearWaypointsGiveAStraightLine() {
    // Chord-length knots of points on a line make η(z) = λ_0 + z·(λ_last − λ_0) exactly.
    const Posture a(0.1, -0.2, 0.3), d(0.5, 0.4, -0.7);
    const std::vector<Posture> w = {a, a + 0.1 * d, a + 0.55 * d, a + d};
    const PosturePath path(w, PathInterpolation::CubicSpline);
    for (int i = 0; i <= 50; ++i) {
      const double z = i / 50.0;
      QVERIFY((path.eta(z) - (a + z * d)).norm() < 1e-13);
      QVERIFY((path.deta(z) - d).norm() < 1e-12);
      QVERIFY(path.ddeta(z).norm() < 1e-10);
    }
  }

  void linearPath() {
    const auto w = randomWaypoints(4, 7);
    const PosturePath path(w, PathInterpolation::Linear);
    const auto& z = path.knots();
    for (std::size_t k = 0; k + 1 < z.size(); ++k) {
      const double mid = 0.5 * (z[k] + z[k + 1]);
      QVERIFY((path.eta(mid) - 0.5 * (w[k] + w[k + 1])).norm() < kExact);
      QVERIFY((path.deta(mid) - (w[k + 1] - w[k]) / (z[k + 1] - z[k])).norm() < 1e-10);
      QCOMPARE_EQ(path.ddeta(mid).norm(), 0.0);
      // At a knot η′ is the derivative of the segment starting there.
      QVERIFY((path.deta(z[k]) - (w[k + 1] - w[k]) / (z[k + 1] - z[k])).norm() < 1e-10);
    }
    // Constant speed in posture space: |η′| = total chord length on every segment.
    double total = 0.0;
    for (std::size_t k = 1; k < w.size(); ++k) total += (w[k] - w[k - 1]).norm();
    QVERIFY(std::abs(path.deta(0.3).norm() - total) < 1e-10);
  }

  void clampedOutside() {
    const auto w = randomWaypoints(4, 8);
    const PosturePath path(w, PathInterpolation::CubicSpline);
    QVERIFY((path.eta(-0.5) - w.front()).norm() < kExact);
    QVERIFY((path.eta(1.7) - w.back()).norm() < kExact);
    QVERIFY((path.deta(-0.5) - path.deta(0.0)).norm() < kExact);
    QVERIFY((path.deta(1.7) - path.deta(1.0)).norm() < kExact);
  }

  void duplicatesAreMergedAndConstantPathsWork() {
    const Posture a(0.1, 0.2, 0.3), b(0.4, -0.1, 0.0), c(0.9, 0.5, 0.2);
    const PosturePath merged({a, a, b, b, c}, PathInterpolation::CubicSpline);
    const PosturePath plain({a, b, c}, PathInterpolation::CubicSpline);
    QCOMPARE(merged.knots().size(), std::size_t{3});
    for (int i = 0; i <= 20; ++i) QVERIFY((merged.eta(i / 20.0) - plain.eta(i / 20.0)).norm() < kExact);
    const PosturePath still({a, a, a}, PathInterpolation::CubicSpline);
    for (double z : {0.0, 0.4, 1.0}) {
      const PathPoint p = still.evaluate(z);
      QVERIFY((p.eta - a).norm() == 0.0);
      QCOMPARE_EQ(p.deta.norm(), 0.0);
      QCOMPARE_EQ(p.ddeta.norm(), 0.0);
      QVERIFY(p.eta.allFinite());
    }
  }

  void twoWaypointsAreALine() {
    const Posture a(0.0, 0.0, 0.0), b(0.6, -0.3, 0.5);
    const PosturePath path({a, b}, PathInterpolation::CubicSpline);
    QVERIFY((path.eta(0.25) - (a + 0.25 * (b - a))).norm() < kExact);
    QVERIFY(path.ddeta(0.25).norm() < kExact);
  }
};

QTEST_APPLESS_MAIN(TestPosturePath)
#include "test_posture_path.moc"
