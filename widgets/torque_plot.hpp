// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Joint torques against time, like the paper's Fig. 6: the nominal torques τ_ff (dashed)
/// and the applied torques τ (solid), one joint or all, shown live up to the playback time.

#include <QWidget>

#include <memory>

#include "widgets/plot_series.hpp"

class QComboBox;
class QCustomPlot;

namespace posturelab::widgets {

/// QCustomPlot of τ_ff and τ with a joint selector ("all", "joint 1" … "joint n").
/// Drag and wheel zoom the axes; double-click resets the view; hovering reads off a value.
class TorquePlot : public QWidget {
  Q_OBJECT
 public:
  explicit TorquePlot(QWidget* parent = nullptr);
  ~TorquePlot() override;

  /// The run's torques: `feedforward` τ_ff and `applied` τ [N·m], same t and joint count
  /// (either may have no joints, e.g. PD has no τ_ff worth showing). Keeps the selected joint
  /// if it still exists. Shows everything until setPlaybackTime is called.
  void setTorques(const JointSeries& feedforward, const JointSeries& applied);
  /// Removes all data.
  void clear();
  /// Shows the data with t ≤ `t` [s] and moves the time cursor there. Cost grows with the
  /// change of t, not with the trace length.
  void setPlaybackTime(double t);
  /// Shows joint `joint` (0-based) or all joints (−1), without emitting jointSelected.
  void setSelectedJoint(int joint);

  int selectedJoint() const;
  int jointCount() const;
  /// Samples currently drawn per curve (those with t ≤ playback time).
  int shownSampleCount() const;
  QCustomPlot* plot() const { return plot_; }
  QComboBox* jointSelector() const { return selector_; }
  /// True when the legend sits under the axes (the plot is narrower than kLegendBelowWidth),
  /// false when it is to their right.
  bool legendBelow() const;

  /// Plot widths below this put the legend under the axes, in rows [px].
  static constexpr int kLegendBelowWidth = 620;

 public slots:
  /// Fits the axes to all data of the visible joints (double-click does this).
  void resetView();

 signals:
  /// The user picked a joint in the selector (−1: all).
  void jointSelected(int joint);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// Moves the legend right of or under the axes, as the width asks.
  void placeLegend();
  /// Legend entries a column (right of the axes) or a row (under them); 0: no wrapping.
  int legendWrap() const;
  struct Impl;
  QCustomPlot* plot_ = nullptr;
  QComboBox* selector_ = nullptr;
  std::unique_ptr<Impl> impl_;
};

}  // namespace posturelab::widgets
