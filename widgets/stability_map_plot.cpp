// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/stability_map_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCoreApplication>
#include <qcustomplot.h>

#include "widgets/live_plot.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::widgets {
namespace {

/// This file's translation context: lupdate reads a qualified Tr::tr("…") as a text of it.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(posturelab::widgets::StabilityMapPlot)
};

/// ρ − 1 with the marginal band moved just onto the unstable side, so that the contour runs
/// between marginal and stable points (on the line Kv = dt·Kp for the paper's Euler map).
double edgeValue(double rho) {
  const double f = rho - 1.0;
  return std::abs(f) <= kStabilityTolerance ? 0.5 * kStabilityTolerance : f;
}

}  // namespace

double stabilityShade(double rho) {
  if (!std::isfinite(rho)) return 1.0;
  const double f = rho - 1.0;
  if (std::abs(f) <= kStabilityTolerance) return 0.0;
  const double magnitude = std::clamp((std::log10(std::abs(f)) + 9.0) / 9.0, 0.0, 1.0);
  return f < 0 ? -magnitude : magnitude;
}

QVector<QPointF> stabilityContour(const StabilityMap& map) {
  QVector<QPointF> pieces;
  const std::size_t rows = map.kp.size(), cols = map.kv.size();
  if (rows < 2 || cols < 2) return pieces;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // point (i, j) = (Kp_i, Kv_j); cells between i, i+1 and j, j+1
  auto value = [&](std::size_t i, std::size_t j) { return edgeValue(map.at(i, j)); };
  auto cross = [&](std::size_t i0, std::size_t j0, std::size_t i1, std::size_t j1) {
    const double a = value(i0, j0), b = value(i1, j1);
    const double u = a / (a - b);  // where the linear interpolation is zero
    return QPointF(map.kp[i0] + u * (map.kp[i1] - map.kp[i0]), map.kv[j0] + u * (map.kv[j1] - map.kv[j0]));
  };
  for (std::size_t i = 0; i + 1 < rows; ++i) {
    for (std::size_t j = 0; j + 1 < cols; ++j) {
      QVector<QPointF> hits;
      const std::size_t corners[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
      for (int e = 0; e < 4; ++e) {
        const auto* p = corners[e];
        const auto* q = corners[(e + 1) % 4];
        if ((value(p[0], p[1]) < 0) != (value(q[0], q[1]) < 0)) hits.push_back(cross(p[0], p[1], q[0], q[1]));
      }
      // two crossings: one segment; four (a saddle): two, paired around the cell
      for (int k = 0; k + 1 < hits.size(); k += 2) {
        pieces << hits[k] << hits[k + 1] << QPointF(nan, nan);
      }
    }
  }
  return pieces;
}

void showStabilityMap(QCustomPlot& plot, const StabilityMap& map, const StabilityMapMarks& marks) {
  plot.clearPlottables();
  plot.clearItems();
  plot.plotLayout()->clear();
  const ViewPalette pal = viewPaletteFor(plot.palette());
  QCPAxisRect* rect = new QCPAxisRect(&plot);
  plot.plotLayout()->addElement(0, 0, rect);
  plot.xAxis = rect->axis(QCPAxis::atBottom);
  plot.yAxis = rect->axis(QCPAxis::atLeft);
  plot.xAxis2 = rect->axis(QCPAxis::atTop);
  plot.yAxis2 = rect->axis(QCPAxis::atRight);
  if (!marks.title.isEmpty()) {
    plot.plotLayout()->insertRow(0);
    auto* title = new QCPTextElement(&plot, marks.title);
    title->setTextColor(pal.text);
    plot.plotLayout()->addElement(0, 0, title);
  }
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  x->setLabel(Tr::tr("Kp"));
  y->setLabel(Tr::tr("Kv"));
  for (QCPAxis* axis : {x, y}) {
    if (marks.logarithmic) {
      axis->setScaleType(QCPAxis::stLogarithmic);
      axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    } else {
      axis->setScaleType(QCPAxis::stLinear);
      axis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
    }
  }
  if (map.kp.empty() || map.kv.empty()) {
    plot.replot();
    return;
  }

  auto* heat = new QCPColorMap(x, y);
  heat->setName(Tr::tr("spectral radius"));
  const int nx = static_cast<int>(map.kp.size()), ny = static_cast<int>(map.kv.size());
  heat->data()->setSize(nx, ny);
  heat->data()->setRange(QCPRange(map.kp.front(), map.kp.back()), QCPRange(map.kv.front(), map.kv.back()));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      heat->data()->setCell(i, j, stabilityShade(map.at(static_cast<std::size_t>(i), static_cast<std::size_t>(j))));
  QCPColorGradient gradient;
  gradient.clearColorStops();
  gradient.setColorStopAt(0.0, QColor(33, 102, 172));
  gradient.setColorStopAt(0.5, QColor(247, 247, 247));
  gradient.setColorStopAt(1.0, QColor(178, 24, 43));
  heat->setGradient(gradient);
  heat->setDataRange(QCPRange(-1.0, 1.0));
  heat->setInterpolate(false);
  heat->setTightBoundary(false);

  auto* scale = new QCPColorScale(&plot);
  plot.plotLayout()->addElement(marks.title.isEmpty() ? 0 : 1, 1, scale);
  scale->setType(QCPAxis::atRight);
  heat->setColorScale(scale);
  scale->setGradient(gradient);  // the scale hands its gradient to the map
  scale->setDataRange(QCPRange(-1.0, 1.0));
  // short enough for the bar of a 1280×720 window's dock (the longer one was cut at both ends)
  scale->axis()->setLabel(Tr::tr("ρ − 1 (− stable, + unstable)"));
  QSharedPointer<QCPAxisTickerText> ticks(new QCPAxisTickerText);
  ticks->addTick(-1.0, QStringLiteral("−1"));
  ticks->addTick(-2.0 / 3.0, QStringLiteral("−1e-3"));
  ticks->addTick(-1.0 / 3.0, QStringLiteral("−1e-6"));
  ticks->addTick(0.0, QStringLiteral("0"));
  ticks->addTick(1.0 / 3.0, QStringLiteral("1e-6"));
  ticks->addTick(2.0 / 3.0, QStringLiteral("1e-3"));
  ticks->addTick(1.0, QStringLiteral("≥ 1"));
  scale->axis()->setTicker(ticks);
  auto* margins = new QCPMarginGroup(&plot);
  rect->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  scale->setMarginGroup(QCP::msBottom | QCP::msTop, margins);

  const QVector<QPointF> contour = stabilityContour(map);
  auto* edge = new QCPCurve(x, y);
  edge->setName(Tr::tr("ρ = 1"));
  QVector<double> cx, cy;
  for (const QPointF& p : contour) {
    cx << p.x();
    cy << p.y();
  }
  edge->setData(cx, cy);
  edge->setPen(QPen(pal.text, 1.6));

  if (marks.suggestion) {
    auto* best = new QCPGraph(x, y);
    best->setName(Tr::tr("largest stable gains"));
    best->setData({marks.suggestion->kp}, {marks.suggestion->kv});
    best->setLineStyle(QCPGraph::lsNone);
    best->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(pal.text, 1.5), pal.paper, 10));
  }
  if (marks.sceneGains) {
    auto* own = new QCPGraph(x, y);
    own->setName(Tr::tr("scene gains"));
    own->setData({marks.sceneGains->x()}, {marks.sceneGains->y()});
    own->setLineStyle(QCPGraph::lsNone);
    own->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(pal.text, 2.0), pal.feedforward, 12));
  }
  x->setRange(QCPRange(map.kp.front(), map.kp.back()));
  y->setRange(QCPRange(map.kv.front(), map.kv.back()));
  heat->rescaleAxes();
  // the new rect's inset layout is empty: the legend is its element 0, placed as it is added
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignLeft);
  legend->setLayer(QStringLiteral("legend"));
  legend->setBorderPen(QPen(pal.axis));
  legend->setTextColor(pal.text);
  for (int k = 0; k < plot.plottableCount(); ++k)
    if (plot.plottable(k) != heat) plot.plottable(k)->addToLegend(legend);
  stylePlotColours(&plot);
  // after stylePlotColours (it styles plot.legend, which this legend became): opaque, since
  // over the map's dark red a translucent box leaves the text unreadable
  legend->setBrush(pal.paper);
  for (QCPAxis* axis : scale->axis()->axisRect()->axes()) {
    axis->setBasePen(QPen(pal.axis));
    axis->setTickPen(QPen(pal.axis));
    axis->setSubTickPen(QPen(pal.axis));
    axis->setTickLabelColor(pal.text);
    axis->setLabelColor(pal.text);
  }
  plot.replot();
}

}  // namespace posturelab::widgets
