// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/curve_pen.hpp"
#include "widgets/error_plot.hpp"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "widgets/live_plot.hpp"
#include "widgets/spaced_ticker.hpp"
#include "widgets/view_palette.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::widgets {

namespace {

/// Relative headroom above the largest value (linear axes).
constexpr double kLinearHeadroom = 0.08;
/// Factor of headroom below / above the data on logarithmic axes.
constexpr double kLogHeadroom = 2.0;

QString displayName(const ErrorSeries& run) {
  if (!run.label.isEmpty()) return run.label;
  if (!run.controller) return {};
  return displayText(posturelab::displayName(*run.controller));
}

}  // namespace

struct ErrorPlot::Impl {
  QCPAxisRect* postureRect = nullptr;
  QCPAxisRect* tipRect = nullptr;
  std::vector<LiveGraph> posture;  ///< one per run
  std::vector<LiveGraph> tip;      ///< one per run
  QVector<ErrorSeries> runs;
  double playbackTime = 0.0;
  bool live = false;
  bool compare = false;
  bool log = false;
  std::unique_ptr<TimeCursor> postureCursor;
  std::unique_ptr<TimeCursor> tipCursor;
  HoverReadout* hover = nullptr;
  QSharedPointer<QCPAxisTickerLog> logTicker;
  QCPLayoutGrid* side = nullptr;       ///< [legend, filler]: right of the panels
  QCPMarginGroup* margins = nullptr;   ///< lines the two panels up (left/right or top/bottom)
  bool sideBySide = false;             ///< the tip panel right of the posture panel
};

ErrorPlot::ErrorPlot(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  compareBox_ = new QCheckBox(tr("Compare controllers"), this);
  compareBox_->setToolTip(tr("Show feedforward, PD, open loop and computed torque together"));
  logBox_ = new QCheckBox(tr("Log scale"), this);
  plot_ = new QCustomPlot(this);
  setAccessibleName(tr("Tracking errors"));
  setAccessibleDescription(tr("Posture error and tip error over time, one line per controller, up to the playback "
                              "time."));
  plot_->setAccessibleName(tr("Tracking error plot"));
  plot_->setAccessibleDescription(tr("Posture error in radians and tip error in metres against time in seconds; hover "
                                     "for values, wheel to zoom, double-click to fit."));
  styleTimePlot(plot_);

  // posture error on top, tip error below, one t axis
  impl_->postureRect = plot_->axisRect();
  impl_->tipRect = new QCPAxisRect(plot_);
  plot_->plotLayout()->addElement(1, 0, impl_->tipRect);
  impl_->margins = new QCPMarginGroup(plot_);
  impl_->postureRect->setMarginGroup(QCP::msLeft | QCP::msRight, impl_->margins);
  impl_->tipRect->setMarginGroup(QCP::msLeft | QCP::msRight, impl_->margins);
  for (QCPAxisRect* r : {impl_->postureRect, impl_->tipRect}) styleAxisRect(r);
  impl_->postureRect->axis(QCPAxis::atLeft)->setLabel(tr("posture error [rad]"));
  impl_->postureRect->axis(QCPAxis::atBottom)->setTickLabels(false);
  impl_->tipRect->axis(QCPAxis::atLeft)->setLabel(tr("tip error [m]"));
  impl_->tipRect->axis(QCPAxis::atBottom)->setLabel(tr("t [s]"));
  QCPAxis* a = impl_->postureRect->axis(QCPAxis::atBottom);
  QCPAxis* b = impl_->tipRect->axis(QCPAxis::atBottom);
  connect(a, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), b,
          [b](const QCPRange& r) { if (b->range() != r) b->setRange(r); });
  connect(b, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), a,
          [a](const QCPRange& r) { if (a->range() != r) a->setRange(r); });
  impl_->logTicker = QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog);

  plot_->legend->setVisible(true);
  plot_->legend->setBrush(viewPaletteFor(plot_->palette()).legendFill);
  plot_->legend->setBorderPen(QPen(viewPaletteFor(plot_->palette()).grid));
  // the legend right of the posture-error panel, at its top, never over the data
  auto* side = new QCPLayoutGrid;
  impl_->side = side;
  plot_->plotLayout()->addElement(0, 1, side);
  plot_->plotLayout()->setColumnStretchFactor(1, 0.001);
  impl_->postureRect->insetLayout()->take(plot_->legend);
  side->addElement(0, 0, plot_->legend);
  side->addElement(1, 0, new QCPLayoutElement(plot_));
  side->setRowStretchFactor(0, 0.001);
  side->setRowStretchFactor(1, 1.0);
  side->setMargins(QMargins(6, 10, 6, 0));

  impl_->postureCursor = std::make_unique<TimeCursor>(plot_, impl_->postureRect);
  impl_->tipCursor = std::make_unique<TimeCursor>(plot_, impl_->tipRect);
  impl_->postureCursor->setVisible(false);
  impl_->tipCursor->setVisible(false);
  impl_->hover = new HoverReadout(plot_, [this](const QCPGraph* g, double t, double v) {
    const bool tip = g->valueAxis()->axisRect() == impl_->tipRect;
    return QStringLiteral("%1\nt = %2 s\n%3 = %4 %5")
        .arg(g->name())
        .arg(t, 0, 'f', 3)
        .arg(tip ? tr("tip error") : tr("posture error"))
        .arg(v, 0, 'g', 4)
        .arg(tip ? QStringLiteral("m") : QStringLiteral("rad"));
  });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });

  auto* top = new QHBoxLayout;
  top->setContentsMargins(6, 4, 6, 0);
  auto* title = new QLabel(tr("Tracking errors"), this);
  QFont bold = title->font();
  bold.setBold(true);
  title->setFont(bold);
  top->addWidget(title);
  top->addStretch(1);
  top->addWidget(compareBox_);
  top->addWidget(logBox_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(top);
  layout->addWidget(plot_, 1);

  connect(compareBox_, &QCheckBox::toggled, this, [this](bool on) {
    setCompare(on);
    emit compareToggled(on);
  });
  connect(logBox_, &QCheckBox::toggled, this, [this](bool on) {
    setLogScale(on);
    emit logScaleToggled(on);
  });
}

ErrorPlot::~ErrorPlot() = default;

bool ErrorPlot::panelsSideBySide() const { return impl_->sideBySide; }

void ErrorPlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrangePanels(height() < kStackedMinHeight && width() >= kSideBySideMinWidth);
}

void ErrorPlot::arrangePanels(bool sideBySide) {
  if (sideBySide == impl_->sideBySide) return;
  impl_->sideBySide = sideBySide;
  QCPLayoutGrid* layout = plot_->plotLayout();
  for (QCPLayoutElement* element : {static_cast<QCPLayoutElement*>(impl_->tipRect),
                                    static_cast<QCPLayoutElement*>(impl_->side)})
    layout->take(element);
  layout->simplify();
  // Stacked: [posture, side; tip, –], one t axis under both. Side by side: [posture, tip, side],
  // each panel with its own t axis, their tops and bottoms lined up.
  if (sideBySide) {
    layout->addElement(0, 1, impl_->tipRect);
    layout->addElement(0, 2, impl_->side);
    layout->setColumnStretchFactors({1.0, 1.0, 0.001});
  } else {
    layout->addElement(1, 0, impl_->tipRect);
    layout->addElement(0, 1, impl_->side);
    layout->setColumnStretchFactors({1.0, 0.001});
  }
  const QCP::MarginSides lined = sideBySide ? QCP::msTop | QCP::msBottom : QCP::msLeft | QCP::msRight;
  for (QCPAxisRect* r : {impl_->postureRect, impl_->tipRect}) {
    r->setMarginGroup(QCP::msAll, nullptr);
    r->setMarginGroup(lined, impl_->margins);
  }
  QCPAxis* t = impl_->postureRect->axis(QCPAxis::atBottom);
  t->setTickLabels(sideBySide);
  t->setLabel(sideBySide ? tr("t [s]") : QString());
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void ErrorPlot::setRuns(const QVector<ErrorSeries>& runs) {
  plot_->clearGraphs();
  impl_->posture.clear();
  impl_->tip.clear();
  impl_->hover->hide();
  impl_->runs = runs;
  for (const ErrorSeries& run : runs) {
    const QColor colour = controllerColor(run.controller);
    QCPGraph* p = plot_->addGraph(impl_->postureRect->axis(QCPAxis::atBottom),
                                  impl_->postureRect->axis(QCPAxis::atLeft));
    p->setPen(curvePen(colour));
    p->setName(displayName(run));
    impl_->posture.emplace_back(p);
    impl_->posture.back().setData(run.t, run.postureError, impl_->log);
    QCPGraph* q = plot_->addGraph(impl_->tipRect->axis(QCPAxis::atBottom), impl_->tipRect->axis(QCPAxis::atLeft));
    q->setPen(curvePen(colour));
    q->setName(displayName(run));
    q->removeFromLegend();
    impl_->tip.emplace_back(q);
    impl_->tip.back().setData(run.t, run.tipError, impl_->log);
  }
  if (impl_->live) setPlaybackTime(impl_->playbackTime);
  setCompare(impl_->compare);
}

void ErrorPlot::clear() { setRuns({}); }

void ErrorPlot::setPlaybackTime(double t) {
  impl_->live = true;
  impl_->playbackTime = t;
  for (LiveGraph& g : impl_->posture) g.showUpTo(t);
  for (LiveGraph& g : impl_->tip) g.showUpTo(t);
  impl_->postureCursor->setTime(t);
  impl_->tipCursor->setTime(t);
  impl_->postureCursor->setVisible(!impl_->runs.isEmpty());
  impl_->tipCursor->setVisible(!impl_->runs.isEmpty());
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void ErrorPlot::setCompare(bool on) {
  impl_->compare = on;
  {
    const QSignalBlocker block(compareBox_);
    compareBox_->setChecked(on);
  }
  for (std::size_t i = 0; i < impl_->posture.size(); ++i) {
    const bool visible = i == 0 || on;
    impl_->posture[i].graph()->setVisible(visible);
    impl_->tip[i].graph()->setVisible(visible);
    if (visible)
      impl_->posture[i].graph()->addToLegend();
    else
      impl_->posture[i].graph()->removeFromLegend();
  }
  plot_->legend->setVisible(plot_->legend->itemCount() > 0);
  resetView();
}

void ErrorPlot::setLogScale(bool on) {
  impl_->log = on;
  {
    const QSignalBlocker block(logBox_);
    logBox_->setChecked(on);
  }
  for (QCPAxisRect* r : {impl_->postureRect, impl_->tipRect}) {
    QCPAxis* y = r->axis(QCPAxis::atLeft);
    y->setScaleType(on ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (on)
      y->setTicker(impl_->logTicker);
    else
      useSpacedTicker(y);
    y->setNumberFormat(on ? QStringLiteral("eb") : QStringLiteral("gb"));
    y->setNumberPrecision(on ? 0 : 6);
    y->grid()->setSubGridVisible(true);
  }
  for (LiveGraph& g : impl_->posture) g.setLogSafe(on);
  for (LiveGraph& g : impl_->tip) g.setLogSafe(on);
  resetView();
}

bool ErrorPlot::compare() const { return impl_->compare; }
bool ErrorPlot::logScale() const { return impl_->log; }
int ErrorPlot::runCount() const { return static_cast<int>(impl_->runs.size()); }

int ErrorPlot::shownSampleCount() const {
  return impl_->posture.empty() ? 0 : impl_->posture.front().shownCount();
}

int ErrorPlot::visibleCurveCount() const {
  return static_cast<int>(std::count_if(impl_->posture.begin(), impl_->posture.end(),
                                        [](const LiveGraph& g) { return g.graph()->visible(); }));
}

void ErrorPlot::resetView() {
  bool anyKey = false;
  QCPRange keys;
  auto fit = [&](std::vector<LiveGraph>& graphs, QCPAxis* y) {
    bool any = false;
    QCPRange values;
    for (const LiveGraph& g : graphs) {
      if (!g.graph()->visible()) continue;
      bool found = false;
      const QCPRange k = g.keyRange(found);
      if (found) {
        keys = anyKey ? QCPRange(std::min(keys.lower, k.lower), std::max(keys.upper, k.upper)) : k;
        anyKey = true;
      }
      const QCPRange v = g.valueRange(found, impl_->log);
      if (found) {
        values = any ? QCPRange(std::min(values.lower, v.lower), std::max(values.upper, v.upper)) : v;
        any = true;
      }
    }
    if (impl_->log) {
      if (!any) values = QCPRange(1e-6, 1.0);
      y->setRange(values.lower / kLogHeadroom, values.upper * kLogHeadroom);
    } else {
      const double top = any ? std::max(values.upper, 0.0) : 1.0;
      const double bottom = any ? std::min(values.lower, 0.0) : 0.0;
      const double span = std::max(top - bottom, 1e-12);
      y->setRange(bottom, top + span * kLinearHeadroom);
    }
  };
  fit(impl_->posture, impl_->postureRect->axis(QCPAxis::atLeft));
  fit(impl_->tip, impl_->tipRect->axis(QCPAxis::atLeft));
  impl_->postureRect->axis(QCPAxis::atBottom)->setRange(anyKey && keys.size() > 0 ? keys : QCPRange(0.0, 1.0));
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace posturelab::widgets
