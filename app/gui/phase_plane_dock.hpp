// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Phase plane dock's content: for a time-optimal scene, the retimer's phase plane (the
/// profile ż(z) under the maximum-velocity curve and the controllable bound, widgets/
/// phase_plane_plot.hpp), retimed off the GUI thread on a DebouncedJob whenever the scene
/// changes (load, edit, waypoint drag: a newer scene supersedes the job in flight). Any other
/// scene, or one the motors cannot time, shows a one-line explanation instead.

#include <QWidget>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::widgets {
class PhasePlanePlot;
}

namespace posturelab::gui {

class PhasePlaneDock : public QWidget {
  Q_OBJECT

 public:
  explicit PhasePlaneDock(QWidget* parent = nullptr);
  ~PhasePlaneDock() override;

  /// Retimes `scene` with its phase plane (debounced) or explains why there is none.
  void setScene(const Scene& scene);
  /// Whether a retiming was requested and not yet shown.
  bool isComputing() const { return job_.isBusy(); }
  widgets::PhasePlanePlot* plot() const { return plot_; }

  /// The explanation of a scene that is not time-optimal.
  static QString notTimeOptimal();

 private:
  widgets::PhasePlanePlot* plot_ = nullptr;
  bool timeOptimal_ = false;  ///< the scene shown last is time-optimal (its deliveries are wanted)
  DebouncedJob job_;
};

}  // namespace posturelab::gui
