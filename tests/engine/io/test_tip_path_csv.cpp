// SPDX-License-Identifier: GPL-3.0-or-later
// The tip path CSV of track-tip: header x,y, ≥ 2 rows, one-line refusals naming the line.
#include <QtTest>

#include "posturelab/io/tip_path_csv.hpp"

using namespace posturelab;

class TestTipPathCsv : public QObject {
  Q_OBJECT
 private slots:
  void readsRowsInOrder() {
    const auto points = parseTipPathCsv("\xEF\xBB\xBFx,y\r\n0.5,-0.25\r\n\r\n 1e-1 , +0.3\n");
    QVERIFY2(points.ok(), points.error().c_str());
    QCOMPARE(points->size(), std::size_t{2});
    QCOMPARE((*points)[0], Eigen::Vector2d(0.5, -0.25));
    QCOMPARE((*points)[1], Eigen::Vector2d(0.1, 0.3));
  }

  void refusalsNameTheLine() {
    const struct {
      const char* text;
      const char* expected;
    } cases[] = {
        {"", "header must be 'x,y'"},
        {"a,b\n1,2\n3,4\n", "line 1: the header"},
        {"x,y\n1,2\n", "at least 2"},
        {"x,y\n1,2\n3\n", "line 3: needs exactly two values"},
        {"x,y\n1,2\n3,4,5\n", "line 3: needs exactly two values"},
        {"x,y\n1,2\nnan,4\n", "line 3: x is not a finite number"},
        {"x,y\n1,2\n3,4m\n", "line 3: y is not a finite number"},
    };
    for (const auto& c : cases) {
      const auto points = parseTipPathCsv(c.text);
      QVERIFY(!points.ok());
      QVERIFY2(points.error().find(c.expected) != std::string::npos, points.error().c_str());
      QVERIFY(points.error().find('\n') == std::string::npos);
    }
    const auto missing = loadTipPathCsv("/nonexistent/tip.csv");
    QVERIFY(!missing.ok());
    QVERIFY(missing.error().find("/nonexistent/tip.csv") == 0);
  }
};

QTEST_APPLESS_MAIN(TestTipPathCsv)
#include "test_tip_path_csv.moc"
