// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Paints the workspace (grid, reach circle, obstacles, tip trails, serpenoid curve, arms, base,
/// tick labels, overlay, legend) from a plain data snapshot onto any QPainter of any size: the
/// WorkspaceView widget, a QImage (PNG export, animation frames on a worker thread) or a
/// QSvgGenerator. Touches no QWidget, so it is safe off the GUI thread.

#include <QColor>
#include <QFont>
#include <QFontMetrics>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QVector>

#include <vector>

#include "posturelab/model/obstacle.hpp"
#include "widgets/view_palette.hpp"

class QPainter;

namespace posturelab::widgets {

/// Half the side of a square handle [px].
inline constexpr double kHandleHalf = 4.5;
/// How near the cursor must be to a handle to grab it [px]; also the waypoint tip handle's size.
inline constexpr double kHandleGrab = 8.0;
/// Distance of the box rotation handle beyond the box's top edge [px].
inline constexpr double kRotateHandleOffset = 24.0;
/// Fraction of the target left as margin around the scene when fitting.
inline constexpr double kFitMargin = 0.08;

/// World [m] (y up) ↔ device pixels (y down): `centre` is drawn at the middle of `size`.
struct WorkspaceTransform {
  QPointF centre{0.4, 0.0};     ///< world point at the middle of the target [m]
  double pixelsPerMetre = 600;  ///< zoom [px/m], > 0
  QSizeF size{640, 480};        ///< target size [px]

  /// World point [m] → pixel: x = W/2 + (x_w − c_x)·s, y = H/2 − (y_w − c_y)·s.
  QPointF toPixel(const QPointF& world) const {
    return {size.width() / 2.0 + (world.x() - centre.x()) * pixelsPerMetre,
            size.height() / 2.0 - (world.y() - centre.y()) * pixelsPerMetre};
  }
  /// Pixel → world point [m].
  QPointF toWorld(const QPointF& pixel) const {
    return {centre.x() + (pixel.x() - size.width() / 2.0) / pixelsPerMetre,
            centre.y() - (pixel.y() - size.height() / 2.0) / pixelsPerMetre};
  }
};

/// One contact point of the arm with an obstacle, as drawn: a dot at `point` and, when the
/// plant reports a force, an arrow along `normal` (the obstacle's push on the link) of length
/// force × WorkspaceFrame::contactArrowScale.
struct WorkspaceContact {
  QPointF point;   ///< [m]
  QPointF normal;  ///< unit [-]; (0, 0) when unknown
  double force = 0.0;  ///< normal force [N] ≥ 0; 0: an overlap without force (rigid plant)
};

/// Everything the workspace shows at one instant, in world metres. Plain data: copyable to a
/// worker thread.
struct WorkspaceFrame {
  QVector<QPointF> actualArm;    ///< actual joint positions, base first (n+1) [m]; empty: none
  QVector<QPointF> desiredArm;   ///< desired ghost q_d (n+1) [m]; empty: none
  QVector<QPointF> waypointArm;  ///< the selected waypoint's posture (n+1) [m]; empty: none
  double linkWidth = 0.02;       ///< capsule diameter of every link [m]
  QVector<QPointF> curve;        ///< serpenoid curve of the desired posture [m]
  QVector<QPointF> desiredTrail; ///< whole desired tip trail [m]
  QVector<QPointF> actualTrail;  ///< whole actual tip trail [m]
  int trailShownCount = -1;      ///< trail points drawn (samples up to the playback time); −1: all
  std::vector<Obstacle> obstacles;  ///< in scene order
  QVector<int> contactObstacles; ///< obstacles touching the arm (indices into `obstacles`)
  QVector<int> contactLinks;     ///< links touching them (0-based)
  QVector<WorkspaceContact> contactPoints;  ///< contact points and forces (dots and arrows)
  /// Arrow length per newton [m/N] (one scale for a whole run, so arrows compare); > 0.
  double contactArrowScale = 0.01;
  /// A persistent message drawn as a wrapped banner across the top (e.g. the divergence); empty: none.
  QString bannerText;
  QString overlayText;           ///< top-left status text; empty: none
  QVector<QPointF> drawnTipPath; ///< the tip polyline the user drew [m], its points marked; empty: none
  bool drawnTipPathFailed = false;  ///< the last tracking of drawnTipPath was refused: drawn in the contact colour
  /// The colours to paint with (the view's palette, so exports look like the screen).
  ViewPalette colours;
};

/// Interactive chrome drawn over a frame in the widget only (never in exports): the selected
/// obstacle's outline and handles, the waypoint ghost's tip handle and label, the unreachable
/// tip target.
struct WorkspaceChrome {
  int selectedObstacle = -1;  ///< −1: none
  int waypointIndex = -1;     ///< 0-based; −1: no tip handle
  bool unreachable = false;
  QPointF unreachableTarget;  ///< [m]
  QString unreachableMessage;
};

/// Where paintWorkspace writes its labels [px]: the obstacles' names (in scene order, those in
/// view with a name), each placed where it meets no other name and no obstacle, and the
/// selected waypoint's label beyond its tip where it meets no arm, obstacle or name.
struct WorkspaceLabels {
  QVector<QRectF> obstacleNames;
  QVector<QString> obstacleTexts;
  QRectF waypoint;       ///< empty: no waypoint label
  QString waypointText;
};
/// The labels of `frame` seen through `view`, written in the font of `metrics`; `chrome` null: no waypoint label.
WorkspaceLabels workspaceLabels(const WorkspaceFrame& frame, const WorkspaceTransform& view, const QFontMetrics& metrics,
                                const WorkspaceChrome* chrome);

/// Where paintWorkspace draws the legend (top right) and the divergence banner (at most two
/// lines, left of the legend) [px]; empty rectangles: none. Text in `font` at `device`'s DPI
/// (null: the screen's), as paintWorkspace on that device.
struct WorkspaceOverlay {
  QRectF legend;
  QRect banner;
  QString bannerText;  ///< the banner's text as drawn (shortened in the middle to fit)
};
WorkspaceOverlay workspaceOverlay(const WorkspaceFrame& frame, const WorkspaceTransform& view, const QFont& font,
                                  QPaintDevice* device = nullptr);

/// Paints `frame` seen through `view` onto `painter` (the target is view.size pixels), text in
/// `font` (its point size converts at the painter device's logical DPI). `chrome` null: none.
/// `backgroundDrawn`: the target already holds paintWorkspaceBackground's picture of the
/// same frame and view (a cached copy), so it is not painted again.
void paintWorkspace(QPainter& painter, const WorkspaceFrame& frame, const WorkspaceTransform& view,
                    const QFont& font, const WorkspaceChrome* chrome = nullptr, bool backgroundDrawn = false);

/// What paintWorkspace paints first and what it depends on: the background, the metric grid,
/// the world axes and the reach circle |p − base| = ℓ. Opaque: it covers the whole target.
void paintWorkspaceBackground(QPainter& painter, const WorkspaceFrame& frame, const WorkspaceTransform& view);

/// Everything paintWorkspaceBackground's picture depends on; equal keys give equal pictures.
struct WorkspaceBackgroundKey {
  QPointF centre;
  double pixelsPerMetre = 0.0;
  QSizeF size;
  QRgb background = 0, grid = 0, gridMinor = 0, axis = 0, reach = 0;
  QPointF reachBase;
  double reachRadius = -1.0;  ///< [m]; −1: no arm, no circle
  bool operator==(const WorkspaceBackgroundKey&) const = default;
};
WorkspaceBackgroundKey workspaceBackgroundKey(const WorkspaceFrame& frame, const WorkspaceTransform& view);

/// The world rectangle [m] holding everything drawn: the arm's reach disc |p − base| ≤ ℓ, arms,
/// ghosts, curve and obstacles. A default rectangle when the frame is empty.
QRectF workspaceBounds(const WorkspaceFrame& frame);
/// The view of size `size` [px] in which `bounds` [m] fills the target with kFitMargin around.
WorkspaceTransform fitWorkspace(const QRectF& bounds, const QSizeF& size);

/// Outline of an obstacle in pixels (circles as a 48-gon).
QPolygonF obstacleOutline(const Obstacle& obstacle, const WorkspaceTransform& view);
/// Resize / vertex handles of an obstacle [px].
QVector<QPointF> obstacleHandles(const Obstacle& obstacle, const WorkspaceTransform& view);
/// The round rotation handle above a box [px].
QPointF boxRotateHandle(const BoxObstacle& box, const WorkspaceTransform& view);
/// The four corners of a box [m], counter-clockwise from (−w/2, −h/2) in its own frame.
std::vector<Eigen::Vector2d> boxCornerPoints(const BoxObstacle& box);

}  // namespace posturelab::widgets
