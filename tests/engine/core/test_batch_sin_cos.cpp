// SPDX-License-Identifier: GPL-3.0-or-later
// batchSinCos and batchSinCosOfRunningSum (engine/core/batch_sin_cos.hpp), against std::sin and
// std::cos: within 4 ulp of the result (near a zero of sin or cos, 2 ulp of the argument) at
// every count (full vectors and the masked 1–3 tail lanes), the running sum bit for bit what
// batchSinCos gives for the same partial sums (the forward kinematics and the trace rows rely
// on it), its return value the last sum, and no value written past count.
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "posturelab/core/batch_sin_cos.hpp"

using namespace posturelab;

namespace {

/// |a − b| in units of the last place of b.
double ulps(double a, double b) {
  const double unit = std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / unit;
}

/// One unit in the last place of x.
double ulpOf(double x) { return std::nextafter(std::abs(x), std::numeric_limits<double>::infinity()) - std::abs(x); }

/// Within 4 ulp of the exact `expected`, or, near a zero of sin or cos (where an ulp of the
/// result is tiny), within 2 ulp of the argument: the error of reducing x by a multiple of π/2
/// is absolute, of the order of an ulp of x.
bool closeEnough(double value, double expected, double x) {
  return ulps(value, expected) <= 4.0 || std::abs(value - expected) <= 2.0 * ulpOf(x);
}

/// Angles as an arm's joints have them: a few radians at most.
std::vector<double> angles(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.5, 3.5);
  std::vector<double> values(static_cast<std::size_t>(count));
  for (double& value : values) value = angle(rng);
  return values;
}

}  // namespace

class TestBatchSinCos : public QObject {
  Q_OBJECT

 private slots:
  void matchesTheScalarFunctions() {
    std::mt19937 rng(5);
    double worst = 0.0, worstUlps = 0.0;
    for (int count = 0; count <= 41; ++count) {
      const std::vector<double> x = angles(count, rng);
      // One sentinel past the end of each output: never written.
      std::vector<double> sine(static_cast<std::size_t>(count) + 1, 7.0), cosine(sine);
      batchSinCos(x.data(), count, sine.data(), cosine.data());
      QCOMPARE(sine.back(), 7.0);
      QCOMPARE(cosine.back(), 7.0);
      for (int i = 0; i < count; ++i) {
        const double s = std::sin(x[i]), c = std::cos(x[i]);
        QVERIFY2(closeEnough(sine[i], s, x[i]), qPrintable(QString::number(x[i], 'g', 17)));
        QVERIFY2(closeEnough(cosine[i], c, x[i]), qPrintable(QString::number(x[i], 'g', 17)));
        worst = std::max({worst, std::abs(sine[i] - s), std::abs(cosine[i] - c)});
        worstUlps = std::max({worstUlps, ulps(sine[i], s), ulps(cosine[i], c)});
      }
    }
    qInfo("worst |batch − std| = %.2e, worst %.1f ulp of the result", worst, worstUlps);
  }

  void runningSumIsBatchSinCosOfThePartialSums() {
    std::mt19937 rng(11);
    for (int count = 0; count <= 41; ++count) {
      const std::vector<double> step = angles(count, rng);
      const double start = 0.25 * count;
      // The partial sums in order, as the kinematics define θ_k.
      std::vector<double> theta(static_cast<std::size_t>(count));
      double sum = start;
      for (int k = 0; k < count; ++k) theta[k] = sum += step[k];
      std::vector<double> sine(static_cast<std::size_t>(count) + 1, 7.0), cosine(sine);
      std::vector<double> expectedSine(static_cast<std::size_t>(count)), expectedCosine(expectedSine);
      batchSinCos(theta.data(), count, expectedSine.data(), expectedCosine.data());
      const double last = batchSinCosOfRunningSum(step.data(), count, start, sine.data(), cosine.data());
      QVERIFY(last == (count > 0 ? theta.back() : start));
      QCOMPARE(sine.back(), 7.0);
      QCOMPARE(cosine.back(), 7.0);
      for (int k = 0; k < count; ++k) {
        // Bit for bit (QCOMPARE on doubles would allow a relative 1e-12).
        QVERIFY2(sine[k] == expectedSine[k], qPrintable(QString::number(theta[k], 'g', 17)));
        QVERIFY2(cosine[k] == expectedCosine[k], qPrintable(QString::number(theta[k], 'g', 17)));
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestBatchSinCos)
#include "test_batch_sin_cos.moc"
