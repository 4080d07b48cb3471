// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A long world-frame polyline (a 10 001-point tip trail) as the few pixel polylines that
/// draw the same picture: consecutive points closer than a tolerance to the last kept point
/// are merged (the drawn line moves by less than the tolerance), and segments that miss the
/// clip rectangle are dropped, which splits the polyline into runs. Each run carries the
/// length of the kept polyline before it, so a dashed pen continues its pattern across a gap
/// (QPen::setDashOffset).

#include <QPolygonF>
#include <QRectF>
#include <QVector>

#include <vector>

#include "widgets/workspace_painter.hpp"

namespace posturelab::widgets {

/// Merge distance for the workspace's trails [px]: below what antialiasing can show.
inline constexpr double kTrailTolerancePixels = 0.5;

/// One connected piece of a decimated, clipped pixel polyline.
struct PixelPolylineRun {
  QPolygonF points;          ///< ≥ 2 points [px]
  double startLength = 0.0;  ///< length of the kept polyline before points[0] [px]
};

/// The first `count` points of `world` [m] mapped by `view` to pixels, with every point but
/// the first and the last dropped when it lies within `tolerance` [px] of the last kept point,
/// and only the segments whose bounding box meets `clip` [px] kept (in order, as runs).
std::vector<PixelPolylineRun> pixelPolyline(const QVector<QPointF>& world, int count, const WorkspaceTransform& view,
                                            const QRectF& clip, double tolerance);

}  // namespace posturelab::widgets
