// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/workspace_painter.hpp"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "widgets/curve_pen.hpp"
#include "widgets/pixel_polyline.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

namespace {

/// Grid lines at least this far apart [px].
constexpr double kMinGridSpacing = 70.0;
/// Segments of a circle's outline polygon.
constexpr int kCircleSegments = 48;

/// This file's translation context: lupdate reads a qualified Tr::tr("…") as a text of it.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(posturelab::widgets::WorkspaceView)
};

QPointF toQ(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

/// Rotates v by angle [rad] counter-clockwise.
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Pixels beyond the view's edges that still count as inside it (pen widths, labels) [px].
constexpr double kViewMargin = 64.0;
/// The warning box's distance from the left and right edges, and from the bottom edge (above
/// the tick labels) [px].
constexpr int kWarningMargin = 40;
constexpr int kWarningBottom = 24;
/// Lines of the divergence banner at most.
constexpr int kBannerLines = 2;
/// Most grid lines drawn along one axis (a view is a few thousand pixels; lines are ≥ 8 px apart).
constexpr long long kMaxGridLines = 2000;

/// Calls draw(k·spacing) for every multiple of `spacing` in [lo, hi], counting k as an integer
/// (x += spacing stops moving once x is 2^53 spacings from 0) and at most kMaxGridLines times.
template <class Draw>
void forEachGridLine(double lo, double hi, double spacing, Draw draw) {
  if (!(spacing > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return;
  const double first = std::ceil(lo / spacing);
  const double last = std::floor(hi / spacing);
  if (!std::isfinite(first) || !std::isfinite(last) || last - first > kMaxGridLines) return;
  for (double k = first; k <= last; k += 1.0) draw(k * spacing);
}

/// Bounding box of an obstacle in pixels, from its geometry (no outline polygon built).
QRectF obstacleBounds(const Obstacle& o, const WorkspaceTransform& view) {
  if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
    const QPointF centre = view.toPixel(QPointF(c->center.x(), c->center.y()));
    const double r = c->radius * view.pixelsPerMetre;
    return QRectF(centre - QPointF(r, r), centre + QPointF(r, r));
  }
  QRectF bounds;
  auto add = [&](const Eigen::Vector2d& q) {
    const QPointF px = view.toPixel(QPointF(q.x(), q.y()));
    bounds = bounds.isNull() ? QRectF(px, QSizeF(1e-9, 1e-9)) : bounds.united(QRectF(px, QSizeF(1e-9, 1e-9)));
  };
  if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
    for (const auto& q : boxCornerPoints(*b)) add(q);
  } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
    for (const auto& q : g->points) add(q);
  }
  return bounds;
}

/// A "nice" grid spacing (1, 2 or 5 × 10^k) [m] at least `minimum` [m].
double niceStep(double minimum) {
  const double decade = std::pow(10.0, std::floor(std::log10(minimum)));
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * decade >= minimum) return f * decade;
  return 10.0 * decade;
}

QRectF pointsBounds(const QVector<QPointF>& points) {
  if (points.isEmpty()) return {};
  double x0 = points[0].x(), x1 = x0, y0 = points[0].y(), y1 = y0;
  for (const QPointF& p : points) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

QRectF unite(const QRectF& a, const QRectF& b) {
  if (a.isNull()) return b;
  if (b.isNull()) return a;
  return a.united(b);
}

/// Sum of the segment lengths of a polyline [m].
double polylineLength(const QVector<QPointF>& points) {
  double length = 0.0;
  for (int i = 1; i < points.size(); ++i) {
    const QPointF d = points[i] - points[i - 1];
    length += std::hypot(d.x(), d.y());
  }
  return length;
}

/// Draws an arm as capsules (round-capped thick segments) with joint dots.
/// Link strokes wider than this [px] are drawn as their outlines clipped to the view: Qt's
/// raster engine strokes a wide pen over its whole extent, not only the visible part (measured
/// here: a 10-link arm at 1e6 px/m, pens 20000 px wide, 1.9 s a stroke; 0 ms clipped), which
/// froze the GUI thread for seconds when zoomed in (the monkey's seed 5).
constexpr double kClippedStrokeWidth = 256.0;
/// A pixel coordinate beyond which a shape is clipped (or culled) before Qt draws it [px].
constexpr double kFarPixel = 16000.0;

/// The link from a to b as a stroke of `width` px with round ends, intersected with `view`.
QPainterPath clippedLink(const QPointF& a, const QPointF& b, double width, const QPainterPath& view) {
  QPainterPath link;
  link.setFillRule(Qt::WindingFill);
  const QPointF d = b - a;
  const double length = std::hypot(d.x(), d.y());
  if (length > 0.0) {
    const QPointF normal(-d.y() / length * width / 2.0, d.x() / length * width / 2.0);
    link.addPolygon(QPolygonF{a + normal, b + normal, b - normal, a - normal, a + normal});
  }
  link.addEllipse(a, width / 2.0, width / 2.0);
  link.addEllipse(b, width / 2.0, width / 2.0);
  return view.intersected(link);
}

/// paintArm for very wide strokes: every shape clipped to the painter's device first.
void paintArmClipped(QPainter& p, const QVector<QPointF>& px, double widthPx, const QColor& fill,
                     const QColor& outline, const QVector<int>& redLinks, const QColor& red, bool ghost) {
  QPainterPath view;
  view.addRect(QRectF(-8.0, -8.0, p.device()->width() + 16.0, p.device()->height() + 16.0));
  const QRectF near = view.boundingRect().adjusted(-widthPx, -widthPx, widthPx, widthPx);
  p.save();
  p.setPen(Qt::NoPen);
  for (int i = 0; i + 1 < px.size(); ++i) {
    if (!near.intersects(QRectF(px[i], px[i + 1]).normalized().adjusted(-1.0, -1.0, 1.0, 1.0))) continue;
    if (!ghost) {
      p.setBrush(outline);
      p.drawPath(clippedLink(px[i], px[i + 1], widthPx + 2.0, view));
    }
    p.setBrush(!ghost && redLinks.contains(i) ? red : fill);
    p.drawPath(clippedLink(px[i], px[i + 1], widthPx, view));
  }
  p.restore();
}

/// An arm's joints closer than this to the last point kept are left out of its stroke [px]
/// (pixelPolyline): a polyline at sub-pixel steps looks the same as the whole one, and a
/// 1000-link arm a few hundred pixels long hands Qt a few hundred points, not a thousand.
constexpr double kArmPointStep = 0.75;
/// Joint dots are drawn when the links are on average at least this many dot diameters long on
/// screen; shorter, the dots merge into a beaded line no one can count (and cost one ellipse a
/// link). So at most (arm length on screen) / (kJointDotSpacing · 2r) dots are drawn.
constexpr double kJointDotSpacing = 1.5;

/// The links of `links` (0-based, any order, repeats allowed) as runs of consecutive links,
/// each run as the joint range [first, last] it covers (link i joins joints i and i + 1).
QVector<std::pair<int, int>> linkRuns(QVector<int> links, int linkCount) {
  std::sort(links.begin(), links.end());
  QVector<std::pair<int, int>> runs;
  for (int link : links) {
    if (link < 0 || link >= linkCount) continue;
    if (!runs.isEmpty() && link <= runs.back().second) {
      runs.back().second = std::max(runs.back().second, link + 1);
      continue;
    }
    runs.push_back({link, link + 1});
  }
  return runs;
}

/// `world` [m] is the arm's joints, `px` the same in pixels.
void paintArm(QPainter& p, const ViewPalette& pal, const QVector<QPointF>& world, const QVector<QPointF>& px,
              const WorkspaceTransform& view, double widthPx, const QColor& fill, const QColor& outline,
              const QVector<int>& redLinks, bool joints) {
  if (px.size() < 2) return;
  const int last = static_cast<int>(px.size()) - 1;
  const QColor red = pal.contact;
  const bool ghost = fill.alpha() < 255;
  // Far-off points take Qt's slow path too (coordinates beyond its raster limit, ~2^15 px).
  const bool farOff = std::any_of(px.begin(), px.end(), [](const QPointF& q) {
    return std::abs(q.x()) > kFarPixel || std::abs(q.y()) > kFarPixel;
  });
  if (widthPx > kClippedStrokeWidth || farOff) {
    paintArmClipped(p, px, widthPx, fill, outline, redLinks, red, ghost);
  } else {
    // The outline, the fill over it and the touching links' runs in red over that, each one
    // thinned polyline (a ghost's one polyline, so that overlapping caps do not darken it).
    const QRectF clip = QRectF(QPointF(0.0, 0.0), view.size)
                            .adjusted(-widthPx - 2.0, -widthPx - 2.0, widthPx + 2.0, widthPx + 2.0);
    const auto stroke = [&](const QVector<QPointF>& points, const QPen& pen) {
      p.setPen(pen);
      for (const PixelPolylineRun& run : pixelPolyline(points, static_cast<int>(points.size()), view, clip, kArmPointStep))
        p.drawPolyline(run.points);
    };
    if (!ghost) stroke(world, QPen(outline, widthPx + 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    stroke(world, QPen(fill, widthPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    if (!ghost)
      for (const auto& [first, end] : linkRuns(redLinks, last))
        stroke(world.mid(first, end - first + 1), QPen(red, widthPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  }
  if (!joints) return;
  const double r = std::clamp(0.22 * widthPx, 1.5, 4.0);
  double screenLength = 0.0;
  for (int i = 0; i < last; ++i) screenLength += std::hypot(px[i + 1].x() - px[i].x(), px[i + 1].y() - px[i].y());
  if (screenLength < kJointDotSpacing * 2.0 * r * last) return;
  p.setPen(QPen(outline, 1.0));
  QColor dot = pal.paper;
  if (ghost) dot.setAlpha(140);
  p.setBrush(dot);
  const QRectF visible = QRectF(0.0, 0.0, p.device()->width(), p.device()->height()).adjusted(-r - 2, -r - 2, r + 2, r + 2);
  for (int i = 1; i + 1 < px.size(); ++i)
    if (visible.contains(px[i])) p.drawEllipse(px[i], r, r);  // only those in view (see kFarPixel)
}

void drawHandle(QPainter& p, const ViewPalette& pal, const QPointF& at, bool round = false) {
  p.setPen(QPen(pal.emphasised(pal.selection, 130), 1.2));
  p.setBrush(pal.paper);
  const QRectF r(at - QPointF(kHandleHalf, kHandleHalf), QSizeF(2 * kHandleHalf, 2 * kHandleHalf));
  if (round)
    p.drawEllipse(r);
  else
    p.drawRect(r);
}

QString tickLabel(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(value) < 0.5 * step) value = 0.0;
  return QString::number(value, 'f', decimals);
}

/// The rectangle of size `size` [px] placed beyond `anchor` in `direction` at `gap` px: it
/// extends away from the anchor (left of it when the direction points left, above when up).
QRectF outwardLabel(const QPointF& anchor, QPointF direction, double gap, const QSizeF& size) {
  const double length = std::hypot(direction.x(), direction.y());
  direction = length > 0.0 ? direction / length : QPointF(1.0, 0.0);
  const QPointF at = anchor + gap * direction;
  // the rectangle's point nearest the anchor sits at `at`: centre shifted by half its size
  const QPointF centre = at + QPointF(direction.x() * size.width() / 2.0, direction.y() * size.height() / 2.0);
  return {centre - QPointF(size.width() / 2.0, size.height() / 2.0), size};
}

/// Whether the segment a–b [px] comes within `margin` px of `box` (the box grown by the margin
/// met by the segment: an end inside it, or the segment crossing one of its edges).
bool segmentMeetsRect(const QPointF& a, const QPointF& b, const QRectF& box, double margin) {
  const QRectF grown = box.adjusted(-margin, -margin, margin, margin);
  if (grown.contains(a) || grown.contains(b)) return true;
  const QLineF segment(a, b);
  const QLineF edges[] = {{grown.topLeft(), grown.topRight()}, {grown.topRight(), grown.bottomRight()},
                          {grown.bottomRight(), grown.bottomLeft()}, {grown.bottomLeft(), grown.topLeft()}};
  for (const QLineF& edge : edges)
    if (segment.intersects(edge, nullptr) == QLineF::BoundedIntersection) return true;
  return false;
}

/// Whether the arm of joints `world` [m] drawn `halfWidth` px either side of its links meets `box` [px].
bool armMeetsRect(const QVector<QPointF>& world, const WorkspaceTransform& view, double halfWidth, const QRectF& box) {
  for (int i = 0; i + 1 < world.size(); ++i)
    if (segmentMeetsRect(view.toPixel(world[i]), view.toPixel(world[i + 1]), box, halfWidth)) return true;
  return false;
}

}  // namespace

WorkspaceLabels workspaceLabels(const WorkspaceFrame& f, const WorkspaceTransform& view, const QFontMetrics& metrics,
                                const WorkspaceChrome* chrome) {
  WorkspaceLabels labels;
  const double width = view.size.width(), height = view.size.height();
  const QRectF viewRect(-kViewMargin, -kViewMargin, width + 2 * kViewMargin, height + 2 * kViewMargin);
  QVector<QRectF> outlines;
  for (const Obstacle& o : f.obstacles) outlines.push_back(obstacleOutline(o, view).boundingRect());
  const double armHalf = std::max(3.0, f.linkWidth * view.pixelsPerMetre) / 2.0 + 1.0;
  const auto meetsAny = [](const QRectF& place, const QVector<QRectF>& boxes) {
    return std::any_of(boxes.begin(), boxes.end(), [&](const QRectF& other) { return other.intersects(place); });
  };
  // Each name below its obstacle, else above, right or left of it: the first place that meets
  // no name placed before it and no obstacle's outline box (the first place when all do).
  // The arm is not avoided: it moves during playback, and the names would jump with it.
  for (std::size_t i = 0; i < f.obstacles.size(); ++i) {
    const Obstacle& o = f.obstacles[i];
    if (o.name.empty() || !obstacleBounds(o, view).intersects(viewRect)) continue;
    const QString text = QString::fromStdString(o.name);
    const QSizeF size = QSizeF(metrics.size(0, text)) + QSizeF(2, 0);
    const QRectF& box = outlines[static_cast<int>(i)];
    const QRectF places[] = {
        QRectF(QPointF(box.left(), box.bottom() + 2), size),
        QRectF(QPointF(box.left(), box.top() - 2 - size.height()), size),
        QRectF(QPointF(box.right() + 4, box.center().y() - size.height() / 2), size),
        QRectF(QPointF(box.left() - 4 - size.width(), box.center().y() - size.height() / 2), size)};
    QRectF chosen = places[0];
    for (const QRectF& place : places)
      if (!meetsAny(place, labels.obstacleNames) && !meetsAny(place, outlines)) {
        chosen = place;
        break;
      }
    labels.obstacleNames.push_back(chosen);
    labels.obstacleTexts.push_back(text);
  }
  // The selected waypoint's label beyond its tip: along the last link if that place meets
  // neither an arm, an obstacle nor a name, else the first free one of the directions turned
  // from there by ±45°, ±90°, ±135° and 180° (along the last link when none is free).
  if (chrome != nullptr && chrome->waypointIndex >= 0 && f.waypointArm.size() >= 2) {
    labels.waypointText = Tr::tr("waypoint %1").arg(chrome->waypointIndex + 1);
    const QPointF tip = view.toPixel(f.waypointArm.back());
    const QPointF along = tip - view.toPixel(f.waypointArm[f.waypointArm.size() - 2]);
    const QSizeF size = metrics.size(0, labels.waypointText);
    const auto placeAt = [&](double turn) {
      const double c = std::cos(turn), sn = std::sin(turn);
      return outwardLabel(tip, QPointF(c * along.x() - sn * along.y(), sn * along.x() + c * along.y()), kHandleGrab + 3.0, size);
    };
    labels.waypoint = placeAt(0.0);
    constexpr double kQuarter = std::numbers::pi / 4.0;
    for (double turn : {0.0, kQuarter, -kQuarter, 2 * kQuarter, -2 * kQuarter, 3 * kQuarter, -3 * kQuarter, 4 * kQuarter}) {
      const QRectF place = placeAt(turn);
      if (meetsAny(place, labels.obstacleNames) || meetsAny(place, outlines)) continue;
      if (armMeetsRect(f.waypointArm, view, armHalf, place) || armMeetsRect(f.actualArm, view, armHalf, place) ||
          armMeetsRect(f.desiredArm, view, armHalf, place))
        continue;
      labels.waypoint = place;
      break;
    }
  }
  return labels;
}

namespace {

/// One row of the legend: its text and the pen of its sample line.
struct LegendEntry {
  QString text;
  QPen pen;
};

/// The legend's rows for what `f` shows, top down.
QVector<LegendEntry> legendEntries(const WorkspaceFrame& f, const WorkspaceTransform& view) {
  const ViewPalette& pal = f.colours;
  QVector<LegendEntry> entries;
  if (!f.actualArm.isEmpty()) entries.push_back({Tr::tr("arm"), QPen(pal.arm, 5.0, Qt::SolidLine, Qt::RoundCap)});
  if (!f.desiredArm.isEmpty())
    entries.push_back({Tr::tr("desired"), QPen(pal.desiredGhost, 5.0, Qt::SolidLine, Qt::RoundCap)});
  if (!f.waypointArm.isEmpty())
    entries.push_back({Tr::tr("waypoint"), QPen(pal.waypointGhost, 5.0, Qt::SolidLine, Qt::RoundCap)});
  if (!f.curve.isEmpty()) entries.push_back({Tr::tr("serpenoid curve"), QPen(pal.curve, 1.5)});
  if (!f.desiredTrail.isEmpty()) entries.push_back({Tr::tr("desired tip"), curvePen(pal.desiredTrail, Qt::DashLine)});
  if (!f.actualTrail.isEmpty()) entries.push_back({Tr::tr("actual tip"), curvePen(pal.actualTrail)});
  if (!f.drawnTipPath.isEmpty())
    entries.push_back({Tr::tr("drawn tip path"), QPen(f.drawnTipPathFailed ? pal.contact : pal.drawnTipPath, 1.6, Qt::DotLine)});
  if (!f.contactObstacles.isEmpty()) entries.push_back({Tr::tr("contact"), QPen(pal.contact, 5.0)});
  bool forces = false;
  for (const WorkspaceContact& c : f.contactPoints) forces = forces || c.force > 0.0;
  if (forces) {
    // the arrow scale as "1 cm on screen = F N" would change with the zoom; say it per 10 px
    const double newtonsPer10px = 10.0 / (view.pixelsPerMetre * f.contactArrowScale);
    entries.push_back({Tr::tr("normal force (10 px = %1 N)").arg(newtonsPer10px, 0, 'g', 2), QPen(pal.emphasised(pal.contact, 150), 2.0)});
  } else if (!f.contactPoints.isEmpty()) {
    entries.push_back({Tr::tr("overlap (no contact force)"), QPen(pal.emphasised(pal.contact, 150), 2.0, Qt::DotLine)});
  }
  return entries;
}

/// Row height of the legend in the font of `fm` [px].
int legendRowHeight(const QFontMetrics& fm) { return fm.height() + 2; }

/// The legend's box in the top-right corner for `entries` (empty when there are none) [px].
QRectF legendBox(const QVector<LegendEntry>& entries, const WorkspaceTransform& view, const QFontMetrics& fm) {
  if (entries.isEmpty()) return {};
  int textWidth = 0;
  for (const LegendEntry& e : entries) textWidth = std::max(textWidth, fm.horizontalAdvance(e.text));
  return QRectF(static_cast<int>(view.size.width()) - textWidth - 48, 8, textWidth + 40,
                legendRowHeight(fm) * entries.size() + 8);
}

/// Paints the legend in the top-right corner; returns its box (empty when there is none) [px].
QRectF paintLegend(QPainter& p, const WorkspaceFrame& f, const WorkspaceTransform& view) {
  const ViewPalette& pal = f.colours;
  const QVector<LegendEntry> entries = legendEntries(f, view);
  const QFontMetrics fm = p.fontMetrics();
  const QRectF box = legendBox(entries, view, fm);
  if (box.isEmpty()) return box;
  const int rowH = legendRowHeight(fm);
  const double textWidth = box.width() - 40;
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setPen(QPen(pal.emphasised(pal.grid, 110), 1.0));
  p.setBrush(pal.legendFill);
  p.drawRect(box);
  p.setRenderHint(QPainter::Antialiasing, true);
  for (int i = 0; i < entries.size(); ++i) {
    const double y = box.top() + 4 + rowH * (i + 0.5);
    p.setPen(entries[i].pen);
    p.drawLine(QPointF(box.left() + 8, y), QPointF(box.left() + 26, y));
    p.setPen(pal.text);
    p.drawText(QRectF(box.left() + 32, y - rowH / 2.0, textWidth + 4, rowH), Qt::AlignVCenter, entries[i].text);
  }
  return box;
}

/// The divergence banner left of `legend` (at most kBannerLines lines of the bold font of
/// `fm`): its box, the text's rect inside it and the text, shortened in the middle to fit.
struct Banner {
  QRect box;
  QRect text;
  QString shown;
};
Banner layoutBanner(const QString& message, const QRectF& legend, const QSizeF& size, const QFontMetrics& fm) {
  // Compact: at most kBannerLines lines left of the legend, shortened in the middle so that
  // what diverged and the advice both stay (the whole message is in the status bar).
  const int width = static_cast<int>(size.width());
  const int right = legend.isEmpty() ? width - 12 : static_cast<int>(legend.left()) - 12;
  const QRect area(12, 34, std::max(80, right - 12), static_cast<int>(size.height()) - 46);
  QString text = message;
  const auto fits = [&](const QString& candidate) {
    return fm.boundingRect(area, Qt::AlignLeft | Qt::TextWordWrap, candidate).height() <= kBannerLines * fm.lineSpacing();
  };
  // shorten by a tenth of the line at a time until it wraps into kBannerLines lines
  for (int budget = kBannerLines * area.width(); !fits(text) && budget > area.width() / 2; budget -= area.width() / 10)
    text = fm.elidedText(message, Qt::ElideMiddle, budget);
  const QRect r = fm.boundingRect(area, Qt::AlignLeft | Qt::TextWordWrap, text);
  return {QRect(area.left() - 6, r.top() - 4, area.width() + 12, r.height() + 8),
          QRect(area.left(), r.top(), area.width(), r.height()), text};
}

}  // namespace

WorkspaceOverlay workspaceOverlay(const WorkspaceFrame& frame, const WorkspaceTransform& view, const QFont& font,
                                  QPaintDevice* device) {
  WorkspaceOverlay overlay;
  const QFontMetrics regular = device ? QFontMetrics(font, device) : QFontMetrics(font);
  overlay.legend = legendBox(legendEntries(frame, view), view, regular);
  if (!frame.bannerText.isEmpty()) {
    QFont bold = font;
    bold.setBold(true);
    const Banner banner = layoutBanner(frame.bannerText, overlay.legend, view.size,
                                       device ? QFontMetrics(bold, device) : QFontMetrics(bold));
    overlay.banner = banner.box;
    overlay.bannerText = banner.shown;
  }
  return overlay;
}

namespace {

/// The selection outline and handles, the waypoint tip handle and the unreachable target.
void paintChrome(QPainter& p, const WorkspaceFrame& f, const WorkspaceTransform& view,
                 const QFont& font, const WorkspaceChrome& chrome, const WorkspaceLabels& labels) {
  const ViewPalette& pal = f.colours;
  if (f.waypointArm.size() >= 2 && chrome.waypointIndex >= 0) {
    const QPointF tip = view.toPixel(f.waypointArm.back());
    p.setPen(QPen(pal.emphasised(pal.computedTorque, 120), 1.5));
    p.setBrush(pal.legendFill);
    p.drawEllipse(tip, kHandleGrab - 1.0, kHandleGrab - 1.0);
    p.setPen(pal.emphasised(pal.computedTorque));
    // the label beyond the tip where it meets no arm, obstacle or name (workspaceLabels)
    p.drawText(labels.waypoint, Qt::AlignCenter, labels.waypointText);
    if (chrome.unreachable) {
      const QPointF target = view.toPixel(chrome.unreachableTarget);
      p.setPen(QPen(pal.contact, 1.6, Qt::DashLine));
      p.drawLine(tip, target);
      p.setPen(QPen(pal.contact, 1.6));
      p.drawLine(target + QPointF(-5, -5), target + QPointF(5, 5));
      p.drawLine(target + QPointF(-5, 5), target + QPointF(5, -5));
      // the message in a box along the bottom edge, above the tick labels: never over the arm
      // at the target, and wrapped to the view's width
      QFont bold = font;
      bold.setBold(true);
      p.setFont(bold);
      const int width = static_cast<int>(view.size.width());
      const int height = static_cast<int>(view.size.height());
      const QRect area(kWarningMargin, 0, std::max(40, width - 2 * kWarningMargin), height);
      QRect text = p.fontMetrics().boundingRect(area, Qt::AlignHCenter | Qt::TextWordWrap, chrome.unreachableMessage);
      text.moveBottom(height - kWarningBottom);
      p.setPen(QPen(pal.contact, 1.2));
      p.setBrush(pal.legendFill);
      p.drawRect(text.adjusted(-6, -3, 6, 3));
      p.setPen(pal.emphasised(pal.contact, 130));
      p.drawText(text, Qt::AlignHCenter | Qt::TextWordWrap, chrome.unreachableMessage);
      p.setFont(font);
    }
  }

  const int selected = chrome.selectedObstacle;
  if (selected >= 0 && selected < static_cast<int>(f.obstacles.size())) {
    const Obstacle& o = f.obstacles[static_cast<std::size_t>(selected)];
    p.setPen(QPen(pal.selection, 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(obstacleOutline(o, view));
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      const QPointF top = view.toPixel(toQ(b->center + rotate({0.0, 0.5 * b->size.y()}, b->angle)));
      p.setPen(QPen(pal.selection, 1.0));
      p.drawLine(top, boxRotateHandle(*b, view));
    }
    for (const QPointF& h : obstacleHandles(o, view)) drawHandle(p, pal, h);
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) drawHandle(p, pal, boxRotateHandle(*b, view), true);
  }
}

}  // namespace

std::vector<Eigen::Vector2d> boxCornerPoints(const BoxObstacle& box) {
  const Eigen::Vector2d h = 0.5 * box.size;
  return {box.center + rotate({-h.x(), -h.y()}, box.angle),
          box.center + rotate({h.x(), -h.y()}, box.angle),
          box.center + rotate({h.x(), h.y()}, box.angle),
          box.center + rotate({-h.x(), h.y()}, box.angle)};
}

QPolygonF obstacleOutline(const Obstacle& o, const WorkspaceTransform& view) {
  QPolygonF poly;
  if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
    for (int i = 0; i < kCircleSegments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kCircleSegments;
      poly << view.toPixel(toQ(c->center) + c->radius * QPointF(std::cos(a), std::sin(a)));
    }
  } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
    for (const auto& q : boxCornerPoints(*b)) poly << view.toPixel(toQ(q));
  } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
    for (const auto& q : g->points) poly << view.toPixel(toQ(q));
  }
  return poly;
}

QVector<QPointF> obstacleHandles(const Obstacle& o, const WorkspaceTransform& view) {
  QVector<QPointF> handles;
  if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
    handles << view.toPixel(toQ(c->center) + QPointF(c->radius, 0.0));
  } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
    for (const auto& q : boxCornerPoints(*b)) handles << view.toPixel(toQ(q));
  } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
    for (const auto& q : g->points) handles << view.toPixel(toQ(q));
  }
  return handles;
}

QPointF boxRotateHandle(const BoxObstacle& box, const WorkspaceTransform& view) {
  const Eigen::Vector2d up = rotate({0.0, 1.0}, box.angle);
  const QPointF top = view.toPixel(toQ(box.center + 0.5 * box.size.y() * up));
  // screen y points down: the world direction `up` is (up.x, −up.y) on screen
  return top + kRotateHandleOffset * QPointF(up.x(), -up.y());
}

QRectF workspaceBounds(const WorkspaceFrame& f) {
  QRectF bounds;
  const QVector<QPointF>& armForReach = !f.actualArm.isEmpty() ? f.actualArm : f.desiredArm;
  if (armForReach.size() >= 2) {
    // the reach disc |p − base| ≤ ℓ holds every posture of the arm
    const double reach = polylineLength(armForReach);
    bounds = QRectF(armForReach.front() - QPointF(reach, reach), QSizeF(2 * reach, 2 * reach));
  }
  bounds = unite(bounds, pointsBounds(f.actualArm));
  bounds = unite(bounds, pointsBounds(f.desiredArm));
  bounds = unite(bounds, pointsBounds(f.waypointArm));
  bounds = unite(bounds, pointsBounds(f.curve));
  for (const Obstacle& o : f.obstacles) {
    if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
      bounds = unite(bounds, QRectF(toQ(c->center) - QPointF(c->radius, c->radius),
                                    QSizeF(2 * c->radius, 2 * c->radius)));
    } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      QVector<QPointF> corners;
      for (const auto& p : boxCornerPoints(*b)) corners.push_back(toQ(p));
      bounds = unite(bounds, pointsBounds(corners));
    } else if (const auto* poly = std::get_if<PolygonObstacle>(&o.shape)) {
      QVector<QPointF> points;
      for (const auto& p : poly->points) points.push_back(toQ(p));
      bounds = unite(bounds, pointsBounds(points));
    }
  }
  if (bounds.isNull()) return {-0.1, -0.5, 1.0, 1.0};
  return bounds;
}

WorkspaceTransform fitWorkspace(const QRectF& boundsIn, const QSizeF& size) {
  QRectF bounds = boundsIn;
  if (bounds.width() <= 0.0 && bounds.height() <= 0.0) bounds.adjust(-0.5, -0.5, 0.5, 0.5);
  const double w = std::max(1.0, size.width()) * (1.0 - 2 * kFitMargin);
  const double h = std::max(1.0, size.height()) * (1.0 - 2 * kFitMargin);
  const double scale = std::min(w / std::max(bounds.width(), 1e-9), h / std::max(bounds.height(), 1e-9));
  return {bounds.center(), scale, size};
}

WorkspaceBackgroundKey workspaceBackgroundKey(const WorkspaceFrame& f, const WorkspaceTransform& view) {
  WorkspaceBackgroundKey key;
  key.centre = view.centre;
  key.pixelsPerMetre = view.pixelsPerMetre;
  key.size = view.size;
  key.background = f.colours.background.rgba();
  key.grid = f.colours.grid.rgba();
  key.gridMinor = f.colours.gridMinor.rgba();
  key.axis = f.colours.axis.rgba();
  key.reach = f.colours.reach.rgba();
  const QVector<QPointF>& armForReach = !f.actualArm.isEmpty() ? f.actualArm : f.desiredArm;
  if (armForReach.size() >= 2) {
    key.reachBase = armForReach.front();
    key.reachRadius = polylineLength(armForReach);
  }
  return key;
}

void paintWorkspaceBackground(QPainter& p, const WorkspaceFrame& f, const WorkspaceTransform& view) {
  const ViewPalette& pal = f.colours;
  const double width = static_cast<int>(view.size.width());
  const double height = static_cast<int>(view.size.height());
  const double s = view.pixelsPerMetre;
  auto toPixel = [&view](const QPointF& world) { return view.toPixel(world); };
  p.fillRect(QRectF(0, 0, width, height), pal.background);
  p.setRenderHint(QPainter::Antialiasing, false);

  // ---- metric grid: major lines every `step` m, minor every step/5
  const QPointF topLeft = view.toWorld(QPointF(0, 0));
  const QPointF bottomRight = view.toWorld(QPointF(width, height));
  const double step = niceStep(kMinGridSpacing / s);
  const double minor = step / 5.0;
  auto drawLines = [&](double spacing, const QColor& colour) {
    p.setPen(QPen(colour, 1.0));
    forEachGridLine(topLeft.x(), bottomRight.x(), spacing, [&](double x) {
      const double px = std::round(toPixel({x, 0}).x()) + 0.5;
      p.drawLine(QPointF(px, 0), QPointF(px, height));
    });
    forEachGridLine(bottomRight.y(), topLeft.y(), spacing, [&](double y) {
      const double py = std::round(toPixel({0, y}).y()) + 0.5;
      p.drawLine(QPointF(0, py), QPointF(width, py));
    });
  };
  if (minor * s >= 8.0) drawLines(minor, pal.gridMinor);
  drawLines(step, pal.grid);
  // world axes
  p.setPen(QPen(pal.axis, 1.0));
  const QPointF origin = toPixel({0, 0});
  p.drawLine(QPointF(std::round(origin.x()) + 0.5, 0), QPointF(std::round(origin.x()) + 0.5, height));
  p.drawLine(QPointF(0, std::round(origin.y()) + 0.5), QPointF(width, std::round(origin.y()) + 0.5));

  p.setRenderHint(QPainter::Antialiasing, true);

  // ---- reach circle |p − base| = ℓ
  const QVector<QPointF>& armForReach = !f.actualArm.isEmpty() ? f.actualArm : f.desiredArm;
  if (armForReach.size() >= 2) {
    const double reach = polylineLength(armForReach) * s;
    p.setPen(QPen(pal.reach, 1.0, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(toPixel(armForReach.front()), reach, reach);
  }
}

void paintWorkspace(QPainter& p, const WorkspaceFrame& f, const WorkspaceTransform& view,
                    const QFont& font, const WorkspaceChrome* chrome, bool backgroundDrawn) {
  const ViewPalette& pal = f.colours;
  const double width = static_cast<int>(view.size.width());
  const double height = static_cast<int>(view.size.height());
  const double s = view.pixelsPerMetre;
  auto toPixel = [&view](const QPointF& world) { return view.toPixel(world); };
  p.setFont(font);
  if (!backgroundDrawn) paintWorkspaceBackground(p, f, view);
  p.setRenderHint(QPainter::Antialiasing, true);
  const QPointF topLeft = view.toWorld(QPointF(0, 0));
  const QPointF bottomRight = view.toWorld(QPointF(width, height));
  const double step = niceStep(kMinGridSpacing / s);
  const QVector<QPointF>& armForReach = !f.actualArm.isEmpty() ? f.actualArm : f.desiredArm;

  // ---- obstacles (those outside the view are not drawn: a far one would cost the rasterizer
  // its whole size in pixels)
  const QRectF viewRect(-kViewMargin, -kViewMargin, width + 2 * kViewMargin, height + 2 * kViewMargin);
  for (int i = 0; i < static_cast<int>(f.obstacles.size()); ++i) {
    const Obstacle& o = f.obstacles[static_cast<std::size_t>(i)];
    if (!obstacleBounds(o, view).intersects(viewRect)) continue;
    const bool hit = f.contactObstacles.contains(i);
    QColor fill = hit ? pal.contact : pal.obstacle;
    fill.setAlpha(hit ? 110 : 90);
    p.setBrush(fill);
    p.setPen(QPen(hit ? pal.emphasised(pal.contact, 120) : pal.emphasised(pal.obstacle, 130), 1.4));
    if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
      const double r = c->radius * s;
      p.drawEllipse(toPixel(toQ(c->center)), r, r);
    } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      QPolygonF poly;
      for (const auto& q : boxCornerPoints(*b)) poly << toPixel(toQ(q));
      p.drawPolygon(poly);
    } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
      QPolygonF poly;
      for (const auto& q : g->points) poly << toPixel(toQ(q));
      p.drawPolygon(poly);
    }
  }
  // the names after every obstacle, each where it meets no other name and no obstacle
  const WorkspaceLabels labels = workspaceLabels(f, view, p.fontMetrics(), chrome);
  p.setPen(pal.text);
  for (int i = 0; i < labels.obstacleNames.size(); ++i)
    p.drawText(labels.obstacleNames[i], Qt::AlignLeft | Qt::AlignVCenter, labels.obstacleTexts[i]);

  // ---- tip trails (up to the playback time) and the serpenoid curve
  // A trail has a point per control step (10 001 for a 10 s run at 1 ms): drawn as the pixel
  // polyline that looks the same, sub-pixel steps merged and the parts outside the view left
  // out (widgets/pixel_polyline.hpp); a dashed pen keeps its phase across the left-out parts.
  auto trail = [&](const QVector<QPointF>& points, QPen pen) {
    const int n = f.trailShownCount < 0 ? static_cast<int>(points.size())
                                        : std::min(f.trailShownCount, static_cast<int>(points.size()));
    if (n < 2) return;
    p.setBrush(Qt::NoBrush);
    for (const PixelPolylineRun& run : pixelPolyline(points, n, view, viewRect, kTrailTolerancePixels)) {
      pen.setDashOffset(run.startLength / std::max(1.0, pen.widthF()));
      p.setPen(pen);
      p.drawPolyline(run.points);
    }
  };
  // One device pixel wide (widgets/curve_pen.hpp): a trail of a run at a small dt that
  // oscillates keeps tens of thousands of zig-zag points after the merging, and Qt strokes and
  // fills any wider pen (seconds of GUI thread where the 1-px line takes milliseconds).
  trail(f.desiredTrail, curvePen(pal.desiredTrail, Qt::DashLine));
  trail(f.actualTrail, curvePen(pal.actualTrail));
  if (!f.drawnTipPath.isEmpty()) {
    // The drawn tip path: a dotted polyline with a ring at every point.
    const QColor colour = f.drawnTipPathFailed ? pal.contact : pal.drawnTipPath;
    QPolygonF px(f.drawnTipPath.size());
    for (int i = 0; i < f.drawnTipPath.size(); ++i) px[i] = toPixel(f.drawnTipPath[i]);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(colour, 1.6, Qt::DotLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(px);
    p.setPen(QPen(colour, 1.6));
    for (const QPointF& point : px) p.drawEllipse(point, 4.0, 4.0);
  }
  if (f.curve.size() >= 2) {
    QPolygonF px(f.curve.size());
    for (int i = 0; i < f.curve.size(); ++i) px[i] = toPixel(f.curve[i]);
    p.setPen(QPen(pal.curve, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(px);
  }

  // ---- arms: desired ghost, waypoint ghost, actual
  const double widthPx = std::max(3.0, f.linkWidth * s);
  auto toPixels = [&](const QVector<QPointF>& world) {
    QVector<QPointF> px(world.size());
    for (int i = 0; i < world.size(); ++i) px[i] = toPixel(world[i]);
    return px;
  };
  paintArm(p, pal, f.desiredArm, toPixels(f.desiredArm), view, widthPx, pal.desiredGhost, pal.arm, {}, false);
  paintArm(p, pal, f.waypointArm, toPixels(f.waypointArm), view, widthPx, pal.waypointGhost, pal.computedTorque, {}, true);
  paintArm(p, pal, f.actualArm, toPixels(f.actualArm), view, widthPx, pal.arm, pal.armOutline, f.contactLinks, true);

  // contact points, and the obstacles' normal forces on the arm as arrows
  const QColor forceColour = pal.emphasised(pal.contact, 150);
  for (const WorkspaceContact& c : f.contactPoints) {
    const QPointF at = toPixel(c.point);
    if (c.force > 0.0 && (c.normal.x() != 0.0 || c.normal.y() != 0.0)) {
      const double length = std::max(4.0, c.force * f.contactArrowScale * s);  // [px]
      // pixel direction: y flips
      const QPointF direction(c.normal.x(), -c.normal.y());
      const QPointF tip = at + length * direction;
      const QPointF side(-direction.y(), direction.x());
      p.setPen(QPen(forceColour, 2.0, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(at, tip);
      p.setBrush(forceColour);
      QPolygonF head;
      head << tip + 6.0 * direction << tip - 3.5 * side << tip + 3.5 * side;
      p.drawPolygon(head);
    }
    p.setPen(QPen(pal.paper, 1.0));
    p.setBrush(forceColour);
    p.drawEllipse(at, 3.0, 3.0);
  }

  // base: a small ground symbol under joint 1
  if (!armForReach.isEmpty()) {
    const QPointF b = toPixel(armForReach.front());
    p.setPen(QPen(pal.text, 1.2));
    p.setBrush(pal.background);
    QPolygonF tri;
    tri << b << b + QPointF(-9, 13) << b + QPointF(9, 13);
    p.drawPolygon(tri);
    for (int i = -2; i <= 2; ++i)
      p.drawLine(b + QPointF(4.0 * i + 2, 13), b + QPointF(4.0 * i - 2, 18));
    p.setBrush(pal.paper);
    p.drawEllipse(b, 3.5, 3.5);
  }

  if (chrome != nullptr) paintChrome(p, f, view, font, *chrome, labels);

  // ---- tick labels along the bottom and left edges, unit in the corner
  p.setRenderHint(QPainter::Antialiasing, false);
  QFont small = font;
  small.setPointSizeF(std::max(6.0, font.pointSizeF() - 1.0));
  p.setFont(small);
  p.setPen(pal.text);
  forEachGridLine(topLeft.x(), bottomRight.x(), step, [&](double x) {
    const double px = toPixel({x, 0}).x();
    if (px >= 34) p.drawText(QPointF(px + 3, height - 4), tickLabel(x, step));
  });
  forEachGridLine(bottomRight.y(), topLeft.y(), step, [&](double y) {
    const double py = toPixel({0, y}).y();
    if (py <= height - 18) p.drawText(QPointF(3, py - 3), tickLabel(y, step));
  });
  p.drawText(QPointF(3, height - 4), Tr::tr("[m]"));

  // ---- overlay text and legend
  p.setFont(font);
  if (!f.overlayText.isEmpty()) {
    const QRect r = p.fontMetrics().boundingRect(
        QRect(8, 8, static_cast<int>(width) - 16, static_cast<int>(height)), Qt::AlignLeft, f.overlayText);
    p.fillRect(r.adjusted(-4, -2, 4, 2), pal.legendFill);
    p.drawText(r, Qt::AlignLeft, f.overlayText);
  }
  const QRectF legend = paintLegend(p, f, view);
  if (!f.bannerText.isEmpty()) {
    QFont bold = font;
    bold.setBold(true);
    p.setFont(bold);
    const Banner banner = layoutBanner(f.bannerText, legend, view.size, p.fontMetrics());
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(QPen(pal.emphasised(pal.contact, 130), 1.5));
    p.setBrush(pal.bannerFill);
    p.drawRect(banner.box);
    p.setPen(pal.emphasised(pal.contact, 150));
    p.drawText(banner.text, Qt::AlignLeft | Qt::TextWordWrap, banner.shown);
    p.setFont(font);
  }
}

}  // namespace posturelab::widgets
