// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Stability dock's content: the stability map (engine/sim/stability_map.hpp) of the scene
/// on display over Kp, Kv from a tenth to ten times its gains (log axes), for a chosen
/// integrator, computed off the GUI thread on a DebouncedJob (a newer scene supersedes it,
/// Cancel stops it), drawn by
/// widgets/stability_map_plot with the scene's gains as a marker the user can drag — the
/// release emits gainsChosen once (the main window makes it one undoable edit) — and the
/// largest stable gains for this dt as a suggestion with a button to use them.

#include <optional>

#include <QWidget>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/stability_map.hpp"

class QComboBox;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;

namespace posturelab::gui {

/// Points per axis of the dock's map.
inline constexpr int kStabilityDockGrid = 41;

class StabilityDock : public QWidget {
  Q_OBJECT

 public:
  explicit StabilityDock(QWidget* parent = nullptr);
  ~StabilityDock() override;

  /// Recomputes the map for `scene` (debounced; a computation under way is cancelled).
  void setScene(const Scene& scene);
  /// Whether a map for the scene on display is being computed or waits for the debounce
  /// (false from Cancel on, while the cancelled job winds down).
  bool isComputing() const { return wanted_; }
  /// The map on display; empty before the first one arrived.
  const std::optional<StabilityMap>& map() const { return map_; }
  QCustomPlot* plot() const { return plot_; }
  /// The pixel of the scene-gains marker in plot() coordinates; nullopt when there is none.
  std::optional<QPointF> markerPixel() const;

 signals:
  /// The user dropped the marker or asked for the suggestion: set Kp and Kv (uniform).
  void gainsChosen(double kp, double kv);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Asks job_ for the map of scene_ with the integrator chosen now.
  void requestMap();
  /// The user's Cancel: the job stops, the bar goes, the map on display stays.
  void cancel();
  void display(const StabilityMap& map);
  void setMarker(double kp, double kv);

  QComboBox* integrator_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QLabel* suggestionLabel_ = nullptr;
  QPushButton* useSuggestion_ = nullptr;
  QLabel* note_ = nullptr;

  DebouncedJob job_;
  bool wanted_ = false;  ///< a map was requested and neither delivered nor cancelled
  std::optional<Scene> scene_;
  std::optional<StabilityMap> map_;
  std::optional<QPointF> gains_;        ///< the scene's (Kp, Kv) when uniform
  std::optional<SuggestedGains> suggestion_;
  bool dragging_ = false;
};

}  // namespace posturelab::gui
