// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Recomputes the posture-space obstacle map of one α0 slice (engine/planning/obstacle_map.hpp)
/// off the GUI thread whenever the obstacles, the arm's geometry or the slice change, through a
/// DebouncedJob: a new request supersedes the one in flight; progress and the finished slices
/// arrive on the GUI thread. The map refines progressively: a coarse grid first
/// (coarseNodes() per axis, a few milliseconds), then — once the edits pause for
/// kRefineDelayMilliseconds — the full one (kGridNodes), so that during a drag the coarse map
/// of the newest obstacle position is always on display. A request whose
/// inputs (obstacles, links, width, base, slice) equal the newest request's starts nothing: a
/// gain or timing edit keeps the map. Both grids report progress (rows of the grid in work);
/// cancel() (the user's Cancel) stops the map in flight and keeps the one on display.

#include <atomic>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/planning/obstacle_map.hpp"

namespace posturelab::gui {

/// Debounced, cancellable, off-thread obstacle map of the scene at one α0.
class ObstacleMapRunner : public QObject {
  Q_OBJECT
 public:
  /// Nodes per axis of the full map (docs/design.md section 5: 200 × 200 in ≤ 100 ms).
  static constexpr int kGridNodes = 200;
  /// Nodes per axis of the coarse map shown first, for arms up to kCoarseFullLinks links; a
  /// longer arm's query costs more (n links, n² pairs for self-contact), so its coarse map has
  /// kCoarseNodes·√(kCoarseFullLinks / n) nodes, at least kCoarseMinNodes (coarseNodes()).
  static constexpr int kCoarseNodes = 32;
  static constexpr int kCoarseFullLinks = 10;
  static constexpr int kCoarseMinNodes = 16;
  /// Nodes per axis of the coarse map of an arm of `links` links.
  static int coarseNodes(int links);
  /// Pause after the coarse map before the full one starts [ms]: a newer request within it
  /// (the next mouse move of a drag) supersedes the job before the full map costs anything.
  static constexpr int kRefineDelayMilliseconds = 100;
  /// Delay between the last request and the start [ms] (0: the next pass of the event loop).
  static constexpr int kDebounceMilliseconds = 0;

  explicit ObstacleMapRunner(QObject* parent = nullptr);

  bool isBusy() const { return job_.isBusy(); }
  /// Wall time of the last finished full map [s].
  double lastSeconds() const { return lastSeconds_; }
  /// The scene the last delivered map (coarse or full) was computed for (valid while
  /// `finished` is emitted).
  const Scene& lastScene() const { return lastScene_; }
  /// Map jobs started so far (a request with unchanged inputs starts none).
  int jobsStarted() const { return job_.generation(); }
  /// Maps the user cancelled so far.
  int jobsCancelled() const { return job_.cancelled(); }

 public slots:
  /// Maps `scene`'s obstacles over a1, a2 ∈ [−extent, extent] [rad] at `alpha0` [rad].
  void request(const posturelab::Scene& scene, double alpha0, double extent);
  /// Stops the map in flight (and drops a request not started): `cancelled` follows; the map on
  /// display stays, and the next request computes even with the same inputs. False when idle.
  bool cancel();

 signals:
  /// A finished map (never a cancelled one): the coarse one first, then the full one
  /// (slice.spec.a1Count tells which).
  void finished(const posturelab::PostureSlice& slice);
  /// Rows done of the grid in work (total = its nodes per axis: the coarse grid's, then
  /// kGridNodes), for a progress bar.
  void progress(int done, int total);
  /// A map the user cancelled stopped (nothing was delivered for it after the cancel).
  void cancelled();
  /// The map could not be computed (e.g. an obstacle the world refuses): one line.
  void failed(const QString& message);
  void busyChanged(bool busy);

 private:
  double lastSeconds_ = 0.0;
  Scene lastScene_;
  /// The inputs of the newest request: the arm and obstacles (as a Scene) and the slice.
  std::optional<std::pair<Scene, PostureSliceSpec>> requested_;
  /// Requests that started a job so far (written on the GUI thread, read by the jobs): a job
  /// whose request is no longer the newest skips its full map after the coarse one. A job that
  /// superseded another runs to its end while the newer request waits (DebouncedJob), so
  /// without this the last mouse move of a drag waited for a full map of an older position
  /// (≈ 3 s on a 1000-link arm: the drag's last frame came that long after the release).
  std::shared_ptr<std::atomic<int>> requests_ = std::make_shared<std::atomic<int>>(0);
  DebouncedJob job_{kDebounceMilliseconds};
};

}  // namespace posturelab::gui
