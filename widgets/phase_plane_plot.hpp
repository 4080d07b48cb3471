// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The phase-plane figure of a time-optimal timing: the time scaling ż(z) of the profile
/// against the boundary of the feasible region — the maximum-velocity curve (the largest ż at
/// each z for which some z̈ keeps every joint within f·τ_max and v_max) and the top of the
/// controllable set — as the retimer computed them (PhasePlane, engine/control/
/// time_optimal_scaling.hpp). Where nothing bounds ż the curve leaves the top of the axes.

#include <QWidget>

#include "posturelab/control/time_optimal_scaling.hpp"

class QCustomPlot;
class QLabel;

namespace posturelab::widgets {

/// QCustomPlot of z across [-] and ż up [1/s], with a one-line note under it. The legend sits
/// above the axes, never over the curves (the maximum-velocity curve leaves through the top).
class PhasePlanePlot : public QWidget {
  Q_OBJECT
 public:
  explicit PhasePlanePlot(QWidget* parent = nullptr);

  /// Shows `plane` (vectors of one size ≥ 2) of a timing of duration T [s] and clears the note.
  void setPhasePlane(const PhasePlane& plane, double duration);
  /// Removes the curves and shows `explanation` (one line) instead.
  void showExplanation(const QString& explanation);

  /// Whether curves are shown (false after showExplanation).
  bool hasCurves() const { return hasCurves_; }
  /// The note under the axes (the explanation, or what the curves show).
  QString note() const;
  QCustomPlot* plot() const { return plot_; }

  /// Names of the three graphs (for the legend and the tests).
  static QString profileName();
  static QString boundaryName();
  static QString controllableName();

 protected:
  /// One legend row when the plot is wide enough for the three entries, two rows otherwise.
  void resizeEvent(QResizeEvent* event) override;

 private:
  void style();
  QCustomPlot* plot_ = nullptr;
  QLabel* note_ = nullptr;
  bool hasCurves_ = false;
};

}  // namespace posturelab::widgets
