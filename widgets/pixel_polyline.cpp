// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/pixel_polyline.hpp"

#include <algorithm>
#include <cmath>

namespace posturelab::widgets {

std::vector<PixelPolylineRun> pixelPolyline(const QVector<QPointF>& world, int count, const WorkspaceTransform& view,
                                            const QRectF& clip, double tolerance) {
  std::vector<PixelPolylineRun> runs;
  count = std::min(count, static_cast<int>(world.size()));
  if (count < 2) return runs;
  const double tolerance2 = tolerance * tolerance;
  QPointF kept = view.toPixel(world[0]);
  double length = 0.0;       // of the kept polyline up to `kept` [px]
  bool inRun = false;
  for (int i = 1; i < count; ++i) {
    const QPointF next = view.toPixel(world[i]);
    const double dx = next.x() - kept.x(), dy = next.y() - kept.y();
    const double d2 = dx * dx + dy * dy;
    if (d2 < tolerance2 && i != count - 1) continue;
    // Segment kept → next: drawn when its bounding box meets the clip rectangle.
    const double left = std::min(kept.x(), next.x()), right = std::max(kept.x(), next.x());
    const double top = std::min(kept.y(), next.y()), bottom = std::max(kept.y(), next.y());
    const bool visible = right >= clip.left() && left <= clip.right() && bottom >= clip.top() && top <= clip.bottom();
    if (visible) {
      if (!inRun) {
        runs.push_back({QPolygonF(), length});
        runs.back().points.push_back(kept);
        inRun = true;
      }
      runs.back().points.push_back(next);
    } else {
      inRun = false;
    }
    length += std::sqrt(d2);
    kept = next;
  }
  return runs;
}

}  // namespace posturelab::widgets
