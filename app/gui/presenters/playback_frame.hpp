// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workspace frame (widgets/workspace_painter.hpp) of a run at playback time t, as the
/// workspace view shows it (its only frame builder): actual arm and desired ghost of trace row round(t/dt) (rowAt), the
/// serpenoid curve of the desired posture, the tip trails up to that row, the obstacles in
/// contact with the actual arm, and an overlay "t = … s · controller". Plain engine and Qt GUI
/// types only (no QWidget): one builder per worker thread.

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world.hpp"
#include "widgets/workspace_painter.hpp"

namespace posturelab::gui {

/// Points drawn along the serpenoid curve.
inline constexpr int kPlaybackCurveSamples = 64;

/// The serpenoid curve last drawn, for the posture and length it was sampled at: a new result
/// of the same motion (an obstacle drag) shows the same desired posture, and sampling the
/// curve (a quadrature per point) is then skipped. Kept by the caller across builders.
struct SerpenoidCurveCache {
  Posture posture{0.0, 0.0, 0.0};
  double length = 0.0;          ///< ℓ [m]
  Eigen::Vector2d origin{0.0, 0.0};  ///< the base [m]
  QVector<QPointF> points;      ///< kPlaybackCurveSamples points in the world [m]; empty: none yet
};

class PlaybackFrameBuilder {
 public:
  /// `scene` and `run` must outlive the builder (the run's trace is read, not copied).
  /// `world`: the scene's collision world for the contacts (SimulationResult::world, shared);
  /// null: built here from the scene when it has obstacles.
  /// `curves` (optional, outlives the builder): the curve sampled last, reused when the same.
  /// `sameMotion` (optional): a builder of a run with the same motion (the same tip columns,
  /// RunSceneCache motion ids): its tip trails are taken over (shared) instead of rebuilt.
  PlaybackFrameBuilder(const Scene& scene, const SimulationRun& run,
                       std::shared_ptr<const World> world = nullptr, SerpenoidCurveCache* curves = nullptr,
                       const PlaybackFrameBuilder* sameMotion = nullptr);

  /// The trace row shown at t [s].
  int rowAt(double t) const;
  /// The frame at t [s]: the arm parts of `base` are replaced, its obstacles and link width kept.
  widgets::WorkspaceFrame frameAt(double t, const widgets::WorkspaceFrame& base);
  /// Writes the playback parts of the frame at t [s] into `frame` (actual and desired arm,
  /// curve, trails and their shown count, contacts, overlay text); nothing else is touched.
  /// Returns the trace row shown, −1 (frame untouched) for an empty trace.
  int fillFrame(double t, widgets::WorkspaceFrame& frame);

 private:
  const Scene& scene_;
  const SimulationRun& run_;
  Eigen::VectorXd lengths_;
  QVector<QPointF> desiredTrail_;
  QVector<QPointF> actualTrail_;
  std::shared_ptr<const World> world_;
  std::unique_ptr<WorldWorkspace> workspace_;
  std::optional<WorldReport> report_;
  SerpenoidCurveCache* curves_ = nullptr;
};

}  // namespace posturelab::gui
