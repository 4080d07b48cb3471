// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A stability map (engine/sim/stability_map.hpp) on a QCustomPlot: a heat map of ρ over
/// Kp × Kv (blue stable, white marginal, red unstable, shade by log10 |ρ − 1| from 1e-9 to 1),
/// the ρ = 1 contour (marching squares on ρ − 1, marginal points counted on the unstable side),
/// the scene's gains as a marker and the largest stable gains as a second one. The CLI's
/// --plots and the GUI's Stability dock draw with it.

#include <optional>

#include <QPointF>
#include <QString>

#include "posturelab/sim/stability_map.hpp"

class QCustomPlot;

namespace posturelab::widgets {

/// What to mark on the map besides ρ.
struct StabilityMapMarks {
  std::optional<QPointF> sceneGains;  ///< (Kp, Kv) of the scene; none for per-joint gains
  std::optional<SuggestedGains> suggestion;
  bool logarithmic = false;           ///< log-scaled axes
  QString title;                      ///< e.g. the integrator and dt
};

/// The heat-map colour value of ρ: sign(ρ − 1)·(log10 |ρ − 1| + 9)/9 clamped to [−1, 1], 0 when
/// |ρ − 1| ≤ 1e-9 [-].
double stabilityShade(double rho);

/// Replaces `plot`'s contents by the map and its marks. The marker graph is named "scene gains".
void showStabilityMap(QCustomPlot& plot, const StabilityMap& map, const StabilityMapMarks& marks);

/// The ρ = 1 contour of `map` as polyline pieces in (Kp, Kv), NaN-separated.
QVector<QPointF> stabilityContour(const StabilityMap& map);

}  // namespace posturelab::widgets
