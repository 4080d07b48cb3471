// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Stability dock's content: the stability map (engine/sim/stability_map.hpp) of the scene
/// on display over Kp, Kv from a tenth to ten times its gains (log axes), for a chosen
/// integrator, computed off the GUI thread (a newer scene or Cancel stops it), drawn by
/// widgets/stability_map_plot with the scene's gains as a marker the user can drag — the
/// release emits gainsChosen once (the main window makes it one undoable edit) — and the
/// largest stable gains for this dt as a suggestion with a button to use them.

#include <atomic>
#include <memory>
#include <optional>

#include <QThreadPool>
#include <QTimer>
#include <QWidget>

#include "engine/model/scene.hpp"
#include "engine/sim/stability_map.hpp"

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
  /// Whether a map is being computed or waits for the debounce.
  bool isComputing() const { return computing_ || debounce_.isActive(); }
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
  void start();
  void cancel();
  void display(const StabilityMap& map, std::uint64_t generation);
  void setMarker(double kp, double kv);

  QComboBox* integrator_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QLabel* suggestionLabel_ = nullptr;
  QPushButton* useSuggestion_ = nullptr;
  QLabel* note_ = nullptr;

  QThreadPool pool_;
  QTimer debounce_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::uint64_t generation_ = 0;
  bool computing_ = false;
  std::optional<Scene> scene_;
  std::optional<StabilityMap> map_;
  std::optional<QPointF> gains_;        ///< the scene's (Kp, Kv) when uniform
  std::optional<SuggestedGains> suggestion_;
  bool dragging_ = false;
};

}  // namespace posturelab::gui
