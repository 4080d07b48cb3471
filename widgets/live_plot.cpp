// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/live_plot.hpp"

#include <QMouseEvent>
#include <QPointer>

#include <algorithm>
#include <cmath>
#include <limits>

#include "widgets/min_max_decimation.hpp"
#include "widgets/spaced_ticker.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

namespace {
/// The hover readout snaps to a graph only within this distance [px].
constexpr double kHoverRadius = 40.0;
}  // namespace

LiveGraph::LiveGraph(QCPGraph* graph) : graph_(graph) { graph_->data()->setAutoSqueeze(false); }

void LiveGraph::setData(const QVector<double>& t, const QVector<double>& v, bool logSafe) {
  // A long run is kept as its min/max-per-column copy, once per run (min_max_decimation.hpp):
  // the curves keep every peak, and a replot draws thousands of samples, not every row.
  DecimatedSeries kept = decimateMinMax(t, v);
  t_ = std::move(kept.t);
  v_ = std::move(kept.v);
  v_.resize(t_.size(), std::numeric_limits<double>::quiet_NaN());
  logSafe_ = logSafe;
  showingAll_ = true;
  rebuild();
}

void LiveGraph::setLogSafe(bool logSafe) {
  if (logSafe == logSafe_) return;
  logSafe_ = logSafe;
  rebuild();
}

void LiveGraph::rebuild() {
  full_.resize(t_.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < t_.size(); ++k) {
    const double v = v_[k];
    full_[k] = QCPGraphData(t_[k], (logSafe_ && !(v > 0.0)) ? nan : v);
  }
  graph_->data()->clear();
  shown_ = 0;
  if (showingAll_)
    showAll();
  else
    showUpTo(shownTime_);
}

void LiveGraph::showUpTo(double t) {
  showingAll_ = false;
  shownTime_ = t;
  // n = number of samples with t_k ≤ t
  const int n = static_cast<int>(
      std::upper_bound(t_.constBegin(), t_.constEnd(), t) - t_.constBegin());
  if (n > shown_) {
    graph_->data()->add(full_.mid(shown_, n - shown_), true);
  } else if (n < shown_) {
    if (n == 0)
      graph_->data()->clear();
    else
      graph_->data()->removeAfter(full_[n - 1].key);
  }
  shown_ = n;
}

void LiveGraph::showAll() {
  if (t_.isEmpty()) {
    graph_->data()->clear();
    shown_ = 0;
  } else {
    showUpTo(t_.back());
  }
  showingAll_ = true;
}

QCPRange LiveGraph::valueRange(bool& found, bool positiveOnly) const {
  found = false;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : v_) {
    if (!std::isfinite(v) || (positiveOnly && !(v > 0.0))) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    found = true;
  }
  return found ? QCPRange(lo, hi) : QCPRange();
}

QCPRange LiveGraph::keyRange(bool& found) const {
  found = !t_.isEmpty();
  return found ? QCPRange(t_.front(), t_.back()) : QCPRange();
}

TimeCursor::TimeCursor(QCustomPlot* plot, QCPAxisRect* rect) : line_(new QCPItemStraightLine(plot)) {
  line_->setClipAxisRect(rect);
  for (QCPItemPosition* p : {line_->point1, line_->point2}) {
    p->setAxisRect(rect);
    p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    p->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  line_->point1->setCoords(0.0, 0.0);
  line_->point2->setCoords(0.0, 1.0);
  line_->setSelectable(false);
  QPointer<QCPItemStraightLine> line = line_;
  auto colour = [plot, line] {
    if (line) line->setPen(QPen(viewPaletteFor(plot->palette()).cursor, 1.2));
  };
  colour();
  followPalette(plot, colour);
}

void TimeCursor::setTime(double t) {
  line_->point1->setCoords(t, 0.0);
  line_->point2->setCoords(t, 1.0);
}

void TimeCursor::setVisible(bool visible) { line_->setVisible(visible); }

HoverReadout::HoverReadout(QCustomPlot* plot, Formatter format)
    : QObject(plot), plot_(plot), format_(std::move(format)), tracer_(new QCPItemTracer(plot)),
      label_(new QCPItemText(plot)) {
  tracer_->setStyle(QCPItemTracer::tsCircle);
  tracer_->setSize(7);
  tracer_->setPen(QPen(viewPaletteFor(plot->palette()).text, 1.2));
  tracer_->setInterpolating(false);
  tracer_->setVisible(false);
  tracer_->setSelectable(false);
  label_->setVisible(false);
  label_->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  label_->position->setParentAnchor(tracer_->position);
  label_->position->setCoords(8, -6);
  label_->setPadding(QMargins(4, 2, 4, 2));
  label_->setSelectable(false);
  auto colour = [this] {
    const ViewPalette pal = viewPaletteFor(plot_->palette());
    tracer_->setBrush(pal.paper);
    label_->setBrush(pal.legendFill);
    label_->setPen(QPen(pal.axis));
    label_->setColor(pal.text);
  };
  colour();
  followPalette(plot, colour);
  plot_->setMouseTracking(true);
  plot_->installEventFilter(this);
}

void HoverReadout::hide() {
  tracer_->setVisible(false);
  label_->setVisible(false);
}

bool HoverReadout::eventFilter(QObject* watched, QEvent* event) {
  if (watched == plot_) {
    if (event->type() == QEvent::MouseMove && static_cast<QMouseEvent*>(event)->buttons() == Qt::NoButton) {
      track(static_cast<QMouseEvent*>(event)->position());
    } else if (event->type() == QEvent::Leave) {
      hide();
      plot_->replot(QCustomPlot::rpQueuedReplot);
    }
  }
  return QObject::eventFilter(watched, event);
}

void HoverReadout::track(const QPointF& pixel) {
  const QCPGraph* best = nullptr;
  double bestDistance = kHoverRadius, bestKey = 0.0, bestValue = 0.0;
  for (int i = 0; i < plot_->graphCount(); ++i) {
    QCPGraph* g = plot_->graph(i);
    if (!g->visible() || g->data()->isEmpty() || !g->keyAxis()->axisRect()->rect().contains(pixel.toPoint()))
      continue;
    const double key = g->keyAxis()->pixelToCoord(pixel.x());
    auto it = g->data()->findBegin(key, true);
    if (it == g->data()->constEnd()) continue;
    // the nearer of the samples either side of the cursor's t
    auto next = it + 1;
    if (next != g->data()->constEnd() && std::abs(next->key - key) < std::abs(it->key - key)) it = next;
    if (!std::isfinite(it->value)) continue;
    const QPointF at(g->keyAxis()->coordToPixel(it->key), g->valueAxis()->coordToPixel(it->value));
    const double d = std::hypot(at.x() - pixel.x(), at.y() - pixel.y());
    if (d < bestDistance) {
      bestDistance = d;
      best = g;
      bestKey = it->key;
      bestValue = it->value;
    }
  }
  if (!best) {
    if (tracer_->visible()) {
      hide();
      plot_->replot(QCustomPlot::rpQueuedReplot);
    }
    return;
  }
  tracer_->setClipAxisRect(best->keyAxis()->axisRect());
  label_->setClipAxisRect(best->keyAxis()->axisRect());
  tracer_->position->setAxisRect(best->keyAxis()->axisRect());
  tracer_->position->setAxes(best->keyAxis(), best->valueAxis());
  tracer_->position->setCoords(bestKey, bestValue);
  tracer_->setPen(QPen(viewPaletteFor(plot_->palette()).emphasised(best->pen().color(), 120), 1.5));
  label_->setText(format_(best, bestKey, bestValue));
  // keep the label inside the rect: flip it left of the tracer near the right edge
  const bool flip = pixel.x() > best->keyAxis()->axisRect()->rect().center().x();
  label_->setPositionAlignment((flip ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignBottom);
  label_->position->setCoords(flip ? -8 : 8, -6);
  tracer_->setVisible(true);
  label_->setVisible(true);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void styleTimePlot(QCustomPlot* plot) {
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->setAntialiasedElements(QCP::aePlottables | QCP::aeItems);
  plot->setNoAntialiasingOnDrag(true);
  plot->setMinimumSize(260, 160);
  stylePlotColours(plot);
  followPalette(plot, [plot] {
    stylePlotColours(plot);
    plot->replot(QCustomPlot::rpQueuedReplot);
  });
}

void styleAxisRect(QCPAxisRect* rect) {
  for (QCPAxis* a : {rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft)}) {
    a->grid()->setSubGridVisible(true);
    // labels never run into each other, however short the run or narrow the plot
    useSpacedTicker(a);
  }
  rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  stylePlotColours(rect->parentPlot());
}

void stylePlotColours(QCustomPlot* plot) {
  const ViewPalette pal = viewPaletteFor(plot->palette());
  plot->setBackground(pal.background);
  for (QCPAxisRect* rect : plot->axisRects()) {
    rect->setBackground(pal.background);
    for (QCPAxis* a : rect->axes()) {
      a->setBasePen(a->basePen().style() == Qt::NoPen ? QPen(Qt::NoPen) : QPen(pal.axis, 1.0));
      a->setTickPen(QPen(pal.axis, 1.0));
      a->setSubTickPen(QPen(pal.axis, 1.0));
      a->setTickLabelColor(pal.text);
      a->setLabelColor(pal.text);
      a->grid()->setPen(QPen(pal.grid, 1.0));
      a->grid()->setSubGridPen(QPen(pal.gridMinor, 1.0));
      a->grid()->setZeroLinePen(QPen(pal.axis, 1.0));
    }
  }
  QCPLegend* legend = plot->legend;
  if (legend) {
    legend->setTextColor(pal.text);
    if (legend->brush().style() != Qt::NoBrush) legend->setBrush(pal.legendFill);
    if (legend->borderPen().style() != Qt::NoPen) legend->setBorderPen(QPen(pal.grid, 1.0));
  }
}

}  // namespace posturelab::widgets
