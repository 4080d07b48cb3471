// SPDX-License-Identifier: GPL-3.0-or-later
// formatNumber: the one formatter of numbers in messages (%g-like, significant digits, no
// trailing zeros), against printf's %g (an independent implementation of the same rule).

#include <QTest>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "posturelab/core/number_text.hpp"

using namespace posturelab;

namespace {

std::string printfG(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

}  // namespace

class TestNumberText : public QObject {
  Q_OBJECT
 private slots:
  void examplesOfTheHeader() {
    QCOMPARE(formatNumber(0.005), std::string("0.005"));
    QCOMPARE(formatNumber(1e-05), std::string("1e-05"));
    QCOMPARE(formatNumber(1234567.0), std::string("1.23457e+06"));
    QCOMPARE(formatNumber(8.0), std::string("8"));
    QCOMPARE(formatNumber(-0.25), std::string("-0.25"));
  }

  void nonFiniteValuesAreNamed() {
    QCOMPARE(formatNumber(std::numeric_limits<double>::infinity()), std::string("inf"));
    QCOMPARE(formatNumber(-std::numeric_limits<double>::infinity()), std::string("-inf"));
    QCOMPARE(formatNumber(std::numeric_limits<double>::quiet_NaN()), std::string("nan"));
  }

  void agreesWithPrintfAtEveryPrecision() {
    const double values[] = {0.0, 1.0, -1.5, 0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-7, 123456.789, 9.999995, 1e300, 5e-324};
    for (int digits = 1; digits <= kExactDigits; ++digits)
      for (double value : values)
        QCOMPARE(formatNumber(value, digits), printfG(value, digits));
  }

  void exactDigitsGiveTheSameDoubleBack() {
    const double values[] = {0.1, 1.0 / 3.0, 0.00089486225341922, 2.998972426, std::nextafter(1.0, 2.0)};
    for (double value : values) QCOMPARE(std::stod(formatNumber(value, kExactDigits)), value);
  }

  void outOfRangePrecisionIsClamped() {
    QCOMPARE(formatNumber(1.0 / 3.0, 0), printfG(1.0 / 3.0, 1));
    QCOMPARE(formatNumber(1.0 / 3.0, 40), printfG(1.0 / 3.0, kExactDigits));
  }
};

QTEST_APPLESS_MAIN(TestNumberText)
#include "test_number_text.moc"
