// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Recomputes the posture-space obstacle map of one α0 slice (engine/planning/obstacle_map.hpp)
/// off the GUI thread whenever the obstacles, the arm or the slice change; a new request
/// cancels the one in flight; progress and the finished grid arrive on the GUI thread.

#include <atomic>
#include <memory>
#include <string>

#include <QObject>
#include <QThreadPool>
#include <QTimer>

#include "engine/planning/obstacle_map.hpp"
#include "engine/model/scene.hpp"
#include "widgets/posture_space_view.hpp"

namespace posturelab::gui {

/// Debounced, cancellable, off-thread obstacle map of the scene at one α0.
class ObstacleMapRunner : public QObject {
  Q_OBJECT
 public:
  /// Nodes per axis of the map (DESIGN.md section 5: 200 × 200 in ≤ 100 ms).
  static constexpr int kGridNodes = 200;
  /// Delay between the last request and the start [ms].
  static constexpr int kDebounceMilliseconds = 30;

  explicit ObstacleMapRunner(QObject* parent = nullptr);
  ~ObstacleMapRunner() override;

  bool isBusy() const { return pending_ > 0 || debounce_.isActive(); }
  /// Wall time of the last finished map [s].
  double lastSeconds() const { return lastSeconds_; }

 public slots:
  /// Maps `scene`'s obstacles over a1, a2 ∈ [−extent, extent] [rad] at `alpha0` [rad].
  void request(const posturelab::Scene& scene, double alpha0, double extent);

 signals:
  /// The finished (or, for an arm the world refuses, empty) map.
  void finished(const posturelab::widgets::PostureSliceGrid& grid);
  /// Rows done of total, for a progress bar.
  void progress(int done, int total);
  /// The map could not be computed (e.g. an obstacle the world refuses): one line.
  void failed(const QString& message);
  void busyChanged(bool busy);

 private:
  void start();
  QThreadPool pool_;
  QTimer debounce_;
  Scene scene_;
  double alpha0_ = 0.0;
  double extent_ = 1.5;
  int generation_ = 0;
  int pending_ = 0;
  double lastSeconds_ = 0.0;
  std::shared_ptr<std::atomic<bool>> cancel_;
};

/// The engine's slice as the view's grid (ObstacleHit → Obstacle, NotComputed → Unknown).
widgets::PostureSliceGrid toViewGrid(const PostureSlice& slice);

}  // namespace posturelab::gui
