// SPDX-License-Identifier: GPL-3.0-or-later
// wrapAngle and distanceToSegment (engine/core/plane_math.hpp), against what they must be:
// the wrapped angle differs by a whole number of turns and lies in (−π, π]; the distance is
// the minimum over a dense sampling of the segment.

#include <QTest>

#include <cmath>
#include <numbers>

#include "posturelab/core/plane_math.hpp"

using namespace posturelab;

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

class TestPlaneMath : public QObject {
  Q_OBJECT
 private slots:
  void wrapAngleLandsInTheHalfOpenInterval() {
    for (double angle = -50.0; angle <= 50.0; angle += 0.0137) {
      const double wrapped = wrapAngle(angle);
      QVERIFY2(wrapped > -kPi && wrapped <= kPi, qPrintable(QString::number(angle, 'g', 17)));
      const double turns = (angle - wrapped) / (2.0 * kPi);
      QVERIFY(std::abs(turns - std::round(turns)) < 1e-9);
    }
  }

  void wrapAngleEdges() {
    QCOMPARE(wrapAngle(kPi), kPi);    // π stays (the interval is closed above)
    QCOMPARE(wrapAngle(-kPi), kPi);   // −π is the same direction as π
    QCOMPARE(wrapAngle(0.0), 0.0);
    QCOMPARE(wrapAngle(0.5), 0.5);
    QVERIFY(std::abs(wrapAngle(3.0 * kPi) - kPi) < 1e-12);
  }

  void distanceToSegmentIsTheNearestPoint() {
    const Eigen::Vector2d a(0.2, -0.1), b(1.1, 0.7);
    for (double x = -1.0; x <= 2.0; x += 0.25) {
      for (double y = -1.0; y <= 1.5; y += 0.25) {
        const Eigen::Vector2d p(x, y);
        double nearest = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= 20000; ++k) nearest = std::min(nearest, (p - (a + (b - a) * (k / 20000.0))).norm());
        const double d = distanceToSegment(p, a, b);
        QVERIFY(d <= nearest + 1e-12);
        QVERIFY(nearest - d < 1e-4);  // the sampling's spacing |b − a| / 20000 ≈ 6e-5
      }
    }
  }

  void distanceToADegenerateSegmentIsToItsPoint() {
    const Eigen::Vector2d a(0.3, 0.4);
    QCOMPARE(distanceToSegment(Eigen::Vector2d(0.0, 0.0), a, a), 0.5);
  }
};

QTEST_APPLESS_MAIN(TestPlaneMath)
#include "test_plane_math.moc"
