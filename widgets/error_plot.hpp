// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Tracking errors against time, like the paper's Fig. 7: the posture error ‖η(z_d) − Jλ⁺q‖
/// (top) and the tip error (bottom, same t axis; side by side on a short plot) of one run, or of every controller together
/// when "compare" is on; optional logarithmic value axes.

#include <QVector>
#include <QWidget>

#include <memory>

#include "widgets/plot_series.hpp"

class QCheckBox;
class QCustomPlot;

namespace posturelab::widgets {

/// Two linked axis rects (posture error [rad], tip error [m]) with "compare controllers" and
/// "log scale" check boxes. Drag and wheel zoom; double-click resets; hovering reads off a value.
class ErrorPlot : public QWidget {
  Q_OBJECT
 public:
  explicit ErrorPlot(QWidget* parent = nullptr);
  ~ErrorPlot() override;

  /// The runs to show. runs[0] is the scene's own controller (always shown); the others are
  /// shown only while compare is on. Colours follow the controller name (view_palette).
  void setRuns(const QVector<ErrorSeries>& runs);
  /// Removes all data.
  void clear();
  /// Shows the data with t ≤ `t` [s] and moves the time cursor there (incremental).
  void setPlaybackTime(double t);
  /// Sets the check boxes without emitting.
  void setCompare(bool on);
  void setLogScale(bool on);

  bool compare() const;
  bool logScale() const;
  int runCount() const;
  /// Samples currently drawn per curve (those with t ≤ playback time).
  int shownSampleCount() const;
  /// Curves currently visible in the posture-error panel.
  int visibleCurveCount() const;
  QCustomPlot* plot() const { return plot_; }
  /// True while the tip-error panel is right of the posture-error panel (the widget is shorter
  /// than kStackedMinHeight and at least kSideBySideMinWidth wide), false while it is under it.
  bool panelsSideBySide() const;
  /// Widget heights below this put the two panels side by side [px]: stacked, each had ≈ 60 px
  /// in a 1280×720 window, too little for its value axis label.
  static constexpr int kStackedMinHeight = 340;
  /// Narrower widgets keep the panels stacked whatever their height [px]: side by side, each
  /// time axis would have room for one tick label.
  static constexpr int kSideBySideMinWidth = 600;
  QCheckBox* compareBox() const { return compareBox_; }
  QCheckBox* logScaleBox() const { return logBox_; }

 public slots:
  /// Fits the axes to all data of the visible runs (double-click does this).
  void resetView();

 signals:
  /// The user toggled "compare controllers": the app should supply (or drop) the other runs.
  void compareToggled(bool on);
  /// The user toggled "log scale".
  void logScaleToggled(bool on);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// Puts the tip-error panel right of (true) or under (false) the posture-error panel.
  void arrangePanels(bool sideBySide);
  struct Impl;
  QCustomPlot* plot_ = nullptr;
  QCheckBox* compareBox_ = nullptr;
  QCheckBox* logBox_ = nullptr;
  std::unique_ptr<Impl> impl_;
};

}  // namespace posturelab::widgets
