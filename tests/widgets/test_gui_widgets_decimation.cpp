// SPDX-License-Identifier: GPL-3.0-or-later
// Plot and trail decimation: min/max per column keeps every peak (a single-sample spike
// included), a LiveGraph of a long run plots the decimated copy with its peak, and a tip
// trail's pixel polyline keeps its ends, merges sub-pixel steps and leaves out what is off view.
#include <QTest>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "widgets/live_plot.hpp"
#include "widgets/min_max_decimation.hpp"
#include "widgets/pixel_polyline.hpp"

using posturelab::widgets::decimateMinMax;
using posturelab::widgets::DecimatedSeries;
using posturelab::widgets::kPlotColumns;
using posturelab::widgets::LiveGraph;
using posturelab::widgets::pixelPolyline;
using posturelab::widgets::WorkspaceTransform;

namespace {

/// A smooth signal sampled at `count` rows 1 ms apart, with one row `spike` set to `peak`.
void signal(int count, int spike, double peak, QVector<double>& t, QVector<double>& v) {
  t.resize(count);
  v.resize(count);
  for (int k = 0; k < count; ++k) {
    t[k] = k * 1e-3;
    v[k] = 0.1 * std::sin(k * 1e-3 * 3.0);
  }
  v[spike] = peak;
}

}  // namespace

class TestGuiWidgetsDecimation : public QObject {
  Q_OBJECT
 private slots:
  void singleSamplePeakSurvives() {
    QVector<double> t, v;
    signal(100001, 54321, 7.5, t, v);
    v[777] = -3.25;  // and a single-sample trough
    const DecimatedSeries d = decimateMinMax(t, v);
    QVERIFY(d.t.size() <= 4 * kPlotColumns);
    QVERIFY(d.t.size() < t.size() / 10);
    QCOMPARE(d.t.size(), d.v.size());
    const auto peak = std::max_element(d.v.constBegin(), d.v.constEnd());
    QCOMPARE(*peak, 7.5);
    QCOMPARE(d.t[peak - d.v.constBegin()], t[54321]);
    QCOMPARE(*std::min_element(d.v.constBegin(), d.v.constEnd()), -3.25);
    // the ends and the time order stay
    QCOMPARE(d.t.front(), t.front());
    QCOMPARE(d.t.back(), t.back());
    QVERIFY(std::is_sorted(d.t.constBegin(), d.t.constEnd()));
  }

  void everyColumnKeepsItsExtremes() {
    QVector<double> t, v;
    signal(50000, 10, 1.0, t, v);
    const int columns = 100;
    const DecimatedSeries d = decimateMinMax(t, v, columns);
    const double span = t.back() - t.front();
    auto column = [&](double key) { return std::min(columns - 1, static_cast<int>(std::floor((key - t.front()) / span * columns))); };
    for (int c = 0; c < columns; ++c) {
      double lo = INFINITY, hi = -INFINITY, keptLo = INFINITY, keptHi = -INFINITY;
      for (int k = 0; k < t.size(); ++k)
        if (column(t[k]) == c) lo = std::min(lo, v[k]), hi = std::max(hi, v[k]);
      for (int k = 0; k < d.t.size(); ++k)
        if (column(d.t[k]) == c) keptLo = std::min(keptLo, d.v[k]), keptHi = std::max(keptHi, d.v[k]);
      QCOMPARE(keptLo, lo);
      QCOMPARE(keptHi, hi);
    }
  }

  void shortSeriesStayAsTheyAre() {
    QVector<double> t, v;
    signal(1601, 800, 2.0, t, v);
    const DecimatedSeries d = decimateMinMax(t, v);
    QCOMPARE(d.t, t);
    QCOMPARE(d.v, v);
  }

  void liveGraphPlotsThePeakOfALongRun() {
    QCustomPlot plot;
    LiveGraph graph(plot.addGraph());
    QVector<double> t, v;
    signal(200001, 123457, 42.0, t, v);
    graph.setData(t, v);
    QVERIFY(graph.sampleCount() <= 4 * kPlotColumns);
    bool found = false;
    QCOMPARE(graph.valueRange(found, false).upper, 42.0);
    QVERIFY(found);
    double shownPeak = -INFINITY;
    for (auto it = graph.graph()->data()->constBegin(); it != graph.graph()->data()->constEnd(); ++it)
      shownPeak = std::max(shownPeak, it->value);
    QCOMPARE(shownPeak, 42.0);
    // up to a time before the spike it is not shown, after it it is
    graph.showUpTo(t[123456]);
    shownPeak = -INFINITY;
    for (auto it = graph.graph()->data()->constBegin(); it != graph.graph()->data()->constEnd(); ++it)
      shownPeak = std::max(shownPeak, it->value);
    QVERIFY(shownPeak < 1.0);
  }

  void trailKeepsEndsAndMergesSubPixelSteps() {
    WorkspaceTransform view;
    view.centre = QPointF(0.0, 0.0);
    view.pixelsPerMetre = 100.0;
    view.size = QSizeF(400, 400);
    // 10 001 points along 1 m: 0.01 px apart
    QVector<QPointF> world(10001);
    for (int i = 0; i < world.size(); ++i) world[i] = QPointF(-0.5 + i * 1e-4, 0.0);
    const QRectF clip(0, 0, 400, 400);
    const auto runs = pixelPolyline(world, static_cast<int>(world.size()), view, clip, 0.5);
    QCOMPARE(static_cast<int>(runs.size()), 1);
    const QPolygonF& px = runs.front().points;
    QCOMPARE(px.front(), view.toPixel(world.front()));
    QCOMPARE(px.back(), view.toPixel(world.back()));
    QVERIFY(px.size() <= 201);  // 100 px at ≥ 0.5 px a step
    QVERIFY(px.size() >= 100);
    for (int i = 1; i < px.size() - 1; ++i) QVERIFY(std::hypot(px[i].x() - px[i - 1].x(), px[i].y() - px[i - 1].y()) >= 0.5);
  }

  void trailOffViewIsLeftOutAndDashPhaseCarried() {
    WorkspaceTransform view;
    view.centre = QPointF(0.0, 0.0);
    view.pixelsPerMetre = 100.0;
    view.size = QSizeF(400, 400);
    // in view, far out to the right, back in view
    const QVector<QPointF> world{{-1.0, 0.0}, {1.0, 0.0}, {50.0, 0.0}, {50.0, 1.0}, {1.0, 1.0}, {-1.0, 1.0}};
    const QRectF clip(0, 0, 400, 400);
    const auto runs = pixelPolyline(world, static_cast<int>(world.size()), view, clip, 0.5);
    QCOMPARE(static_cast<int>(runs.size()), 2);
    QCOMPARE_EQ(runs[0].startLength, 0.0);
    QCOMPARE(runs[0].points.size(), 3);  // (−1,0)→(1,0) and (1,0)→(50,0) meet the view
    // the second run starts at (50, 1) after 200 + 4900 + 100 px of polyline
    QCOMPARE(runs[1].startLength, 5200.0);
    QCOMPARE(runs[1].points.back(), view.toPixel(world.back()));
    // only the first `count` points
    QCOMPARE(static_cast<int>(pixelPolyline(world, 1, view, clip, 0.5).size()), 0);
  }
};

QTEST_MAIN(TestGuiWidgetsDecimation)
#include "test_gui_widgets_decimation.moc"
