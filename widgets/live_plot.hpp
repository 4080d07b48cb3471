// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Building blocks the time plots share: a graph shown up to the playback time (updated by the
/// change of t, not rebuilt), a vertical time cursor, and a hover readout (tracer + label).

#include <QObject>
#include <QString>
#include <QVector>

#include <functional>

#include <qcustomplot.h>

namespace posturelab::widgets {

/// A QCPGraph whose whole series is kept aside; showUpTo(t) moves the visible end by
/// appending or removing only the samples between the old and the new time.
class LiveGraph {
 public:
  explicit LiveGraph(QCPGraph* graph);

  /// The whole series: keys t [s] ascending, values v (same size). Shows all of it. A series
  /// longer than 4·kPlotColumns samples is kept as its min/max-per-column copy
  /// (widgets/min_max_decimation.hpp): every peak stays, sampleCount() counts the kept ones.
  /// logSafe: values ≤ 0 become gaps (NaN), for logarithmic value axes.
  void setData(const QVector<double>& t, const QVector<double>& v, bool logSafe = false);
  /// Re-applies the values with or without the log-safe gaps, keeping the shown time.
  void setLogSafe(bool logSafe);
  /// Shows the samples with t ≤ `t`.
  void showUpTo(double t);
  /// Shows everything.
  void showAll();
  /// Samples shown.
  int shownCount() const { return shown_; }
  int sampleCount() const { return static_cast<int>(full_.size()); }
  /// Range of the finite values of the whole series (positive ones only if positiveOnly);
  /// `found` false if there is none.
  QCPRange valueRange(bool& found, bool positiveOnly) const;
  /// Key range of the whole series.
  QCPRange keyRange(bool& found) const;
  QCPGraph* graph() const { return graph_; }

 private:
  void rebuild();
  QCPGraph* graph_;
  QVector<double> t_;
  QVector<double> v_;
  QVector<QCPGraphData> full_;
  int shown_ = 0;
  double shownTime_ = 0.0;
  bool showingAll_ = true;
  bool logSafe_ = false;
};

/// A vertical line at the playback time spanning one axis rect.
class TimeCursor {
 public:
  TimeCursor(QCustomPlot* plot, QCPAxisRect* rect);
  void setTime(double t);
  void setVisible(bool visible);

 private:
  QCPItemStraightLine* line_;
};

/// Hover readout: a tracer on the graph nearest the cursor and a label with its value.
/// `format(graph, t, value)` gives the label text.
class HoverReadout : public QObject {
 public:
  using Formatter = std::function<QString(const QCPGraph* graph, double t, double value)>;
  HoverReadout(QCustomPlot* plot, Formatter format);
  /// Hides the tracer and label (e.g. when the data change).
  void hide();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void track(const QPointF& pixel);
  QCustomPlot* plot_;
  Formatter format_;
  QCPItemTracer* tracer_;
  QCPItemText* label_;
};

/// Shared look of the PostureLab time plots (fonts, grids, margins, interactions); the colours
/// follow the plot's palette (stylePlotColours now and on every palette change).
void styleTimePlot(QCustomPlot* plot);
void styleAxisRect(QCPAxisRect* rect);

/// Colours every axis rect (background, axes, ticks, labels, grids), the legend (text; fill and
/// border unless they are none) and the plot's background from viewPaletteFor(plot->palette()).
void stylePlotColours(QCustomPlot* plot);

}  // namespace posturelab::widgets
