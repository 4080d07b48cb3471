// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The posture space λ = (a1, a2, α0) as three linked 2-D projections (paper Fig. 3a / 4):
/// a1–a2 (large, with the obstacle map of one α0 slice), a1–α0 below it (shares the a1 axis)
/// and α0–a2 to its right (shares the a2 axis). Shows the path η(z), the waypoints, and the
/// desired and actual postures at the playback time. Editing only *emits intents*.

#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <vector>

#include "posturelab/core/posture.hpp"
#include "posturelab/planning/obstacle_map.hpp"

class QCustomPlot;
class QCPAxisRect;

namespace posturelab::widgets {

/// Three linked QCustomPlot panels of the posture space.
///
/// Mouse and keys:
/// - left drag of a waypoint marker: move it within that panel's two coordinates
///   → waypointDragged(k, before, after, finished, dragId); click selects → waypointSelected(k).
/// - double-click on empty space: waypointInsertRequested(index, posture) with the
///   posture at the click (third coordinate taken from the nearest point of the path) and the
///   index where it falls along the path.
/// - Delete / Backspace: waypointRemoveRequested(selected).
/// - context menu on a waypoint: "Move earlier" / "Move later" → waypointMoveRequested(from, to),
///   "Delete waypoint" → waypointRemoveRequested.
/// - wheel / drag on empty space: zoom / pan (linked axes follow); double-click a panel's
///   corner legend or call resetView() to fit.
class PostureSpaceView : public QWidget {
  Q_OBJECT
 public:
  explicit PostureSpaceView(QWidget* parent = nullptr);
  ~PostureSpaceView() override;

  // ---- data to show (none of these emits a signal) ----

  /// The path's waypoints in order [rad]. Refits the view (resetView) when one of them falls
  /// outside it, except while the user drags a waypoint in this view.
  void setWaypoints(const std::vector<Posture>& waypoints);
  /// The path η(z) sampled densely from z = 0 to 1 [rad] (a polyline in each panel). Refits
  /// the view when part of the path falls outside it.
  void setPath(const std::vector<Posture>& samples);
  /// True if every waypoint and path sample lies inside the panels' current axis ranges.
  bool showsAllData() const;
  /// The desired posture η(z_d) and the actual posture Jλ⁺·q at the playback time [rad].
  void setPlaybackPostures(const Posture& desired, const Posture& actual);
  /// Hides or shows the two playback markers (hidden until setPlaybackPostures is called).
  void setPlaybackMarkersVisible(bool visible);
  /// The obstacle map of one α0 slice (engine/planning/obstacle_map.hpp), drawn under the a1–a2
  /// panel: obstacle hits and self-intersections coloured, free and not computed cells clear;
  /// the slice's α0 is marked by a dashed line in the two α0 panels. A slice without cells
  /// (a count of 0, or cells not a1Count·a2Count) removes the map.
  void setObstacleMap(const posturelab::PostureSlice& slice);
  /// Selects waypoint k (−1: none) without emitting waypointSelected.
  void setSelectedWaypoint(int k);

  int selectedWaypoint() const { return selected_; }
  const std::vector<Posture>& waypoints() const { return waypoints_; }

  /// Panels, for tests and for export: 0 = a1–a2, 1 = a1–α0, 2 = α0–a2.
  enum Panel : int { kPanelA1A2 = 0, kPanelA1Alpha0 = 1, kPanelAlpha0A2 = 2 };
  /// Pixel of posture λ in `panel`, in the coordinates of plot() (which receives the mouse).
  QPointF pixelOf(const Posture& lambda, Panel panel) const;
  /// The axis rect of `panel` (its bottom axis is the horizontal coordinate, its left the vertical).
  QCPAxisRect* panelRect(Panel panel) const;
  /// The underlying plot (e.g. to savePng it).
  QCustomPlot* plot() const { return plot_; }

  QSize sizeHint() const override { return {520, 520}; }

 public slots:
  /// Fits all axes to the waypoints, the path and the map, keeping a1 and a2 linked.
  void resetView();

 signals:
  /// The user clicked waypoint k (−1: clicked empty space).
  void waypointSelected(int k);
  /// The user drags waypoint k. `before` is the waypoint when the drag started (the same in
  /// every emission of one drag), `after` where the user wants it now [rad]. finished = true
  /// once on release; emissions with the same dragId belong to one drag (one undo step).
  void waypointDragged(int k, const posturelab::Posture& before,
                       const posturelab::Posture& after, bool finished, int dragId);
  /// Insert `posture` as the new waypoint number `index` (0 ≤ index ≤ count).
  void waypointInsertRequested(int index, const posturelab::Posture& posture);
  /// Remove waypoint k.
  void waypointRemoveRequested(int k);
  /// Move waypoint `from` to position `to` (the others keep their order).
  void waypointMoveRequested(int from, int to);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  /// resetView() if some waypoint or path sample is out of view (not while dragging here).
  void refitIfNeeded();
  /// Pens, brushes and backgrounds from the palette (at construction and on a palette change).
  void applyColours();
  /// Panel under a pixel of plot(), −1 for none.
  int panelAt(const QPointF& pixel) const;
  /// Waypoint marker within grab distance of a pixel in `panel`, −1 for none.
  int waypointAt(const QPointF& pixel, int panel) const;
  /// The posture at a pixel of `panel`: its two coordinates from the pixel, the third from the
  /// nearest path sample; `insertIndex` gets where a waypoint there falls along the path.
  Posture postureAt(const QPointF& pixel, int panel, int* insertIndex) const;
  QCustomPlot* plot_ = nullptr;
  std::unique_ptr<Impl> impl_;
  std::vector<Posture> waypoints_;
  int selected_ = -1;
};

}  // namespace posturelab::widgets
