// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Joint torques against time, like the paper's Fig. 6: the nominal torques τ_ff (dashed)
/// and the applied torques τ (solid), one joint or all, shown live up to the playback time.
/// An arm of more than kMaxCurveJoints joints shows "all joints" as a heat map of τ (joint ×
/// time, widgets/torque_figure.hpp) and one joint's curves when that joint is picked: what a
/// delivery hands to QCustomPlot is bounded whatever the number of links.

#include <QWidget>

#include <memory>
#include <vector>

#include "widgets/plot_series.hpp"
#include "widgets/motor_marks.hpp"
#include "widgets/torque_figure.hpp"

class QComboBox;
class QCustomPlot;
class QCPLegend;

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
  /// The torques of one run as buildTorqueFigure prepared them (off the GUI thread): curves of
  /// every joint up to kMaxCurveJoints joints, else the heat map (or the selected joint's
  /// curves). Keeps the selected joint if it still exists. Null: no data.
  void setFigure(std::shared_ptr<const TorqueFigure> figure);
  /// Removes all data.
  void clear();
  /// Shows the data with t ≤ `t` [s] and moves the time cursor there. Cost grows with the
  /// change of t, not with the trace length.
  void setPlaybackTime(double t);
  /// The motors' torque limit [N·m] as lines at ±`limit` (solid), and ±`feedforwardLimit` (dashed:
  /// f·limit of the time-optimal timing); 0 hides a pair. The fitted view includes them.
  void setTorqueLimits(double limit, double feedforwardLimit);
  /// Shades the stretches of time where the run saturated (widgets/motor_marks.hpp), the
  /// axes' full height, behind the curves; an empty list removes the shading. The legend has an
  /// entry for each pair of lines and for the shading while they are shown.
  void setSaturatedIntervals(const std::vector<TimeInterval>& intervals);
  /// The shaded stretches on display.
  int saturatedIntervalCount() const;
  /// The legend of the limit lines and the shading (MotorLegendItem entries), under the joints'.
  QCPLegend* motorLegend() const;
  /// Shows joint `joint` (0-based) or all joints (−1), without emitting jointSelected.
  void setSelectedJoint(int joint);

  int selectedJoint() const;
  int jointCount() const;
  /// Samples currently drawn per curve (those with t ≤ playback time).
  int shownSampleCount() const;
  /// True while "all joints" of a many-joint arm is shown as the heat map.
  bool showsHeatMap() const;

  /// What the plot holds after a delivery (setTorques, setFigure, a joint picked), i.e. what
  /// that delivery handed to QCustomPlot: the GUI-thread work of a delivery is linear in these
  /// (and in those of the delivery before, which it removed).
  struct DeliveryCost {
    int graphs = 0;        ///< QCPGraphs
    int legendItems = 0;   ///< legend entries
    qsizetype points = 0;  ///< data points of all graphs plus heat-map cells
  };
  DeliveryCost deliveryCost() const;
  QCustomPlot* plot() const { return plot_; }
  QComboBox* jointSelector() const { return selector_; }
  /// True when the legend sits under the axes (the plot is narrower than kLegendBelowWidth and
  /// at least kLegendBelowMinHeight tall), false when it is to their right.
  bool legendBelow() const;

  /// Plot widths below this put the legend under the axes, in rows [px].
  static constexpr int kLegendBelowWidth = 620;
  /// A plot shorter than this keeps the legend right of the axes whatever its width [px]: under
  /// them, the legend's rows and the note took all but ≈ 40 px of a 1280×720 window's dock.
  static constexpr int kLegendBelowMinHeight = 320;

 public slots:
  /// Fits the axes to all data of the visible joints (double-click does this).
  void resetView();

 signals:
  /// The user picked a joint in the selector (−1: all).
  void jointSelected(int joint);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The legend's entries for the limit lines and the saturated shading (after the curves'):
  /// made again for what is on display (none over the heat map).
  void showMotorLegend();
  /// Moves the legend right of or under the axes, as the width asks.
  void placeLegend();
  /// Legend entries a column (right of the axes) or a row (under them); 0: no wrapping.
  int legendWrap() const;
  /// Curves for joints firstJoint … of `torques` (one series per joint), replacing all graphs.
  void showCurves(const JointTorques& torques, int firstJoint, int joints);
  /// Puts legend, note, colour scale (heat map only) and filler (legend on the right only)
  /// into the side grid, in that order.
  void arrangeSide();
  /// The heat map's cells in the colour map.
  void showHeatMap(const TorqueHeatMap& map);
  /// The heat map, its colour scale and the axis label follow showsHeatMap().
  void updateHeatMapVisibility();
  struct Impl;
  QCustomPlot* plot_ = nullptr;
  QComboBox* selector_ = nullptr;
  std::unique_ptr<Impl> impl_;
};

}  // namespace posturelab::widgets
