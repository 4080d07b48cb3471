// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Recomputes the posture-space obstacle map of one α0 slice (engine/planning/obstacle_map.hpp)
/// off the GUI thread whenever the obstacles, the arm or the slice change, through a
/// DebouncedJob: a new request cancels the one in flight; progress and the finished slice
/// arrive on the GUI thread.

#include <QObject>
#include <QString>

#include "app/gui/runners/debounced_job.hpp"
#include "engine/model/scene.hpp"
#include "engine/planning/obstacle_map.hpp"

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

  bool isBusy() const { return job_.isBusy(); }
  /// Wall time of the last finished map [s].
  double lastSeconds() const { return lastSeconds_; }
  /// The scene the last finished map was computed for (valid while `finished` is emitted).
  const Scene& lastScene() const { return lastScene_; }

 public slots:
  /// Maps `scene`'s obstacles over a1, a2 ∈ [−extent, extent] [rad] at `alpha0` [rad].
  void request(const posturelab::Scene& scene, double alpha0, double extent);

 signals:
  /// The finished map (never a cancelled one).
  void finished(const posturelab::PostureSlice& slice);
  /// Rows done of total, for a progress bar.
  void progress(int done, int total);
  /// The map could not be computed (e.g. an obstacle the world refuses): one line.
  void failed(const QString& message);
  void busyChanged(bool busy);

 private:
  double lastSeconds_ = 0.0;
  Scene lastScene_;
  DebouncedJob job_{kDebounceMilliseconds};
};

}  // namespace posturelab::gui
