#include "widgets/workspace_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

namespace {

/// Half the side of a square handle [px].
constexpr double kHandleHalf = 4.5;
/// How near the cursor must be to a handle to grab it [px].
constexpr double kHandleGrab = 8.0;
/// Distance of the box rotation handle beyond the box's top edge [px].
constexpr double kRotateHandleOffset = 24.0;
/// Cursor travel before a press becomes a drag [px].
constexpr double kDragThreshold = 2.0;
/// Smallest circle radius and box side a drag may produce [m].
constexpr double kMinObstacleSize = 1e-3;
/// Zoom per wheel notch (120 units of angleDelta).
constexpr double kZoomPerNotch = 1.2;
/// Limits of the zoom [px/m].
constexpr double kMinPixelsPerMetre = 1.0;
constexpr double kMaxPixelsPerMetre = 1e6;
/// Fraction of the view left as margin around the scene by fitToScene.
constexpr double kFitMargin = 0.08;
/// Grid lines at least this far apart [px].
constexpr double kMinGridSpacing = 70.0;

QPointF toQ(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
Eigen::Vector2d toE(const QPointF& p) { return {p.x(), p.y()}; }

/// Rotates v by angle [rad] counter-clockwise.
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double wrapAngle(double a) {
  // into (−π, π]
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// The four corners of a box [m], counter-clockwise from (−w/2, −h/2) in its own frame.
std::array<Eigen::Vector2d, 4> boxCorners(const BoxObstacle& box) {
  const Eigen::Vector2d h = 0.5 * box.size;
  return {box.center + rotate({-h.x(), -h.y()}, box.angle),
          box.center + rotate({h.x(), -h.y()}, box.angle),
          box.center + rotate({h.x(), h.y()}, box.angle),
          box.center + rotate({-h.x(), h.y()}, box.angle)};
}

/// A "nice" grid spacing (1, 2 or 5 × 10^k) [m] at least `minimum` [m].
double niceStep(double minimum) {
  const double decade = std::pow(10.0, std::floor(std::log10(minimum)));
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * decade >= minimum) return f * decade;
  return 10.0 * decade;
}

QRectF pointsBounds(const QVector<QPointF>& points, int count = -1) {
  const int n = count < 0 ? static_cast<int>(points.size())
                          : std::min(count, static_cast<int>(points.size()));
  if (n == 0) return {};
  double x0 = points[0].x(), x1 = x0, y0 = points[0].y(), y1 = y0;
  for (int i = 1; i < n; ++i) {
    x0 = std::min(x0, points[i].x());
    x1 = std::max(x1, points[i].x());
    y0 = std::min(y0, points[i].y());
    y1 = std::max(y1, points[i].y());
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

/// Distance from p to the segment ab.
double segmentDistance(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a, ap = p - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double s = len2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = ap - s * ab;
  return std::hypot(d.x(), d.y());
}

}  // namespace

/// What the mouse is doing between press and release.
struct WorkspaceView::Interaction {
  enum class Mode {
    None,
    Pan,
    PendingClick,    ///< left press on empty space: a click (deselect) or a pan
    MoveObstacle,
    CircleRadius,
    BoxCorner,
    BoxRotate,
    PolygonVertex,
    WaypointTip,
  };
  Mode mode = Mode::None;
  QPointF pressPixel;
  QPointF lastPixel;
  QPointF pressWorld;
  bool dragging = false;  ///< moved past the drag threshold
  int obstacle = -1;
  int vertex = -1;
  Obstacle before;
  Obstacle after;
  int dragId = 0;
  QPointF tipOffset;      ///< ghost tip − press point [m]
  QPointF lastTarget;
  bool swing = false;
};

WorkspaceView::WorkspaceView(QWidget* parent)
    : QWidget(parent), interaction_(std::make_unique<Interaction>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setContextMenuPolicy(Qt::PreventContextMenu);  // right drag pans
}

WorkspaceView::~WorkspaceView() = default;

void WorkspaceView::setActualArm(const QVector<QPointF>& joints) {
  actualArm_ = joints;
  update();
}

void WorkspaceView::setDesiredArm(const QVector<QPointF>& joints) {
  desiredArm_ = joints;
  update();
}

void WorkspaceView::setLinkWidth(double width) {
  if (width > 0.0 && std::isfinite(width)) linkWidth_ = width;
  update();
}

void WorkspaceView::setCurve(const QVector<QPointF>& curve) {
  curve_ = curve;
  update();
}

void WorkspaceView::setTipTrails(const QVector<QPointF>& desired, const QVector<QPointF>& actual) {
  desiredTrail_ = desired;
  actualTrail_ = actual;
  update();
}

void WorkspaceView::setTrailShownCount(int count) {
  if (count == trailShownCount_) return;
  trailShownCount_ = count;
  update();
}

void WorkspaceView::setObstacles(const std::vector<Obstacle>& obstacles) {
  obstacles_ = obstacles;
  if (selectedObstacle_ >= static_cast<int>(obstacles_.size())) selectedObstacle_ = -1;
  update();
}

void WorkspaceView::setContacts(const QVector<int>& obstacleIndices, const QVector<int>& linkIndices) {
  contactObstacles_ = obstacleIndices;
  contactLinks_ = linkIndices;
  update();
}

void WorkspaceView::setWaypointGhost(int k, const QVector<QPointF>& joints) {
  waypointIndex_ = joints.size() >= 2 ? k : -1;
  waypointArm_ = waypointIndex_ >= 0 ? joints : QVector<QPointF>();
  unreachable_ = false;
  update();
}

void WorkspaceView::setUnreachableTarget(const QPointF& target, const QString& message) {
  unreachable_ = true;
  unreachableTarget_ = target;
  unreachableMessage_ = message.isEmpty() ? tr("out of reach") : message;
  update();
}

void WorkspaceView::clearUnreachableTarget() {
  unreachable_ = false;
  update();
}

void WorkspaceView::setOverlayText(const QString& text) {
  overlayText_ = text;
  update();
}

void WorkspaceView::setView(const QPointF& centre, double pixelsPerMetre) {
  centre_ = centre;
  pixelsPerMetre_ = std::clamp(pixelsPerMetre, kMinPixelsPerMetre, kMaxPixelsPerMetre);
  fittedOnce_ = true;
  update();
}

QPointF WorkspaceView::mapToWorld(const QPointF& pixel) const {
  return {centre_.x() + (pixel.x() - width() / 2.0) / pixelsPerMetre_,
          centre_.y() - (pixel.y() - height() / 2.0) / pixelsPerMetre_};
}

QPointF WorkspaceView::mapFromWorld(const QPointF& world) const {
  return {width() / 2.0 + (world.x() - centre_.x()) * pixelsPerMetre_,
          height() / 2.0 - (world.y() - centre_.y()) * pixelsPerMetre_};
}

QRectF WorkspaceView::sceneBounds() const {
  QRectF bounds;
  const QVector<QPointF>& armForReach = !actualArm_.isEmpty() ? actualArm_ : desiredArm_;
  if (armForReach.size() >= 2) {
    // the reach disc |p − base| ≤ ℓ holds every posture of the arm
    const double reach = polylineLength(armForReach);
    bounds = QRectF(armForReach.front() - QPointF(reach, reach), QSizeF(2 * reach, 2 * reach));
  }
  bounds = unite(bounds, pointsBounds(actualArm_));
  bounds = unite(bounds, pointsBounds(desiredArm_));
  bounds = unite(bounds, pointsBounds(waypointArm_));
  bounds = unite(bounds, pointsBounds(curve_));
  for (const Obstacle& o : obstacles_) {
    if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
      bounds = unite(bounds, QRectF(toQ(c->center) - QPointF(c->radius, c->radius),
                                    QSizeF(2 * c->radius, 2 * c->radius)));
    } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      QVector<QPointF> corners;
      for (const auto& p : boxCorners(*b)) corners.push_back(toQ(p));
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

void WorkspaceView::fitToScene() {
  QRectF bounds = sceneBounds();
  if (bounds.width() <= 0.0 && bounds.height() <= 0.0) bounds.adjust(-0.5, -0.5, 0.5, 0.5);
  const double w = std::max(1, width()) * (1.0 - 2 * kFitMargin);
  const double h = std::max(1, height()) * (1.0 - 2 * kFitMargin);
  const double scale = std::min(w / std::max(bounds.width(), 1e-9), h / std::max(bounds.height(), 1e-9));
  setView(bounds.center(), scale);
}

void WorkspaceView::setSelectedObstacle(int index) {
  selectedObstacle_ = (index >= 0 && index < static_cast<int>(obstacles_.size())) ? index : -1;
  update();
}

// ---------------------------------------------------------------- painting

namespace {

/// Draws an arm as capsules (round-capped thick segments) with joint dots.
void paintArm(QPainter& p, const QVector<QPointF>& px, double widthPx, const QColor& fill,
              const QColor& outline, const QVector<int>& redLinks, bool joints) {
  if (px.size() < 2) return;
  const QColor red = viewPalette().contact;
  const bool ghost = fill.alpha() < 255;
  if (!ghost) {
    QPen pen(outline, widthPx + 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    p.setPen(pen);
    p.drawPolyline(px.constData(), static_cast<int>(px.size()));
    QPen inner(fill, widthPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    p.setPen(inner);
    for (int i = 0; i + 1 < px.size(); ++i) {
      inner.setColor(redLinks.contains(i) ? red : fill);
      p.setPen(inner);
      p.drawLine(px[i], px[i + 1]);
    }
  } else {
    // one polyline so that overlapping caps do not darken the joints
    p.setPen(QPen(fill, widthPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(px.constData(), static_cast<int>(px.size()));
  }
  if (!joints) return;
  const double r = std::clamp(0.22 * widthPx, 1.5, 4.0);
  p.setPen(QPen(ghost ? outline : outline, 1.0));
  p.setBrush(ghost ? QColor(255, 255, 255, 140) : QColor(255, 255, 255));
  for (int i = 1; i + 1 < px.size(); ++i) p.drawEllipse(px[i], r, r);
}

void drawHandle(QPainter& p, const QPointF& at, bool round = false) {
  p.setPen(QPen(viewPalette().selection.darker(130), 1.2));
  p.setBrush(Qt::white);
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

}  // namespace

void WorkspaceView::paintEvent(QPaintEvent* /*event*/) {
  if (!fittedOnce_ && (!actualArm_.isEmpty() || !desiredArm_.isEmpty() || !obstacles_.empty()))
    fitToScene();

  const ViewPalette& pal = viewPalette();
  QPainter p(this);
  p.fillRect(rect(), pal.background);
  p.setRenderHint(QPainter::Antialiasing, false);

  // ---- metric grid: major lines every `step` m, minor every step/5
  const QPointF topLeft = mapToWorld(QPointF(0, 0));
  const QPointF bottomRight = mapToWorld(QPointF(width(), height()));
  const double step = niceStep(kMinGridSpacing / pixelsPerMetre_);
  const double minor = step / 5.0;
  auto drawLines = [&](double spacing, const QColor& colour) {
    p.setPen(QPen(colour, 1.0));
    for (double x = std::ceil(topLeft.x() / spacing) * spacing; x <= bottomRight.x(); x += spacing) {
      const double px = std::round(mapFromWorld({x, 0}).x()) + 0.5;
      p.drawLine(QPointF(px, 0), QPointF(px, height()));
    }
    for (double y = std::ceil(bottomRight.y() / spacing) * spacing; y <= topLeft.y(); y += spacing) {
      const double py = std::round(mapFromWorld({0, y}).y()) + 0.5;
      p.drawLine(QPointF(0, py), QPointF(width(), py));
    }
  };
  if (minor * pixelsPerMetre_ >= 8.0) drawLines(minor, pal.gridMinor);
  drawLines(step, pal.grid);
  // world axes
  p.setPen(QPen(pal.axis, 1.0));
  const QPointF origin = mapFromWorld({0, 0});
  p.drawLine(QPointF(std::round(origin.x()) + 0.5, 0), QPointF(std::round(origin.x()) + 0.5, height()));
  p.drawLine(QPointF(0, std::round(origin.y()) + 0.5), QPointF(width(), std::round(origin.y()) + 0.5));

  p.setRenderHint(QPainter::Antialiasing, true);

  // ---- reach circle |p − base| = ℓ
  const QVector<QPointF>& armForReach = !actualArm_.isEmpty() ? actualArm_ : desiredArm_;
  if (armForReach.size() >= 2) {
    const double reach = polylineLength(armForReach) * pixelsPerMetre_;
    QPen pen(pal.reach, 1.0, Qt::DashLine);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(mapFromWorld(armForReach.front()), reach, reach);
  }

  // ---- obstacles
  for (int i = 0; i < static_cast<int>(obstacles_.size()); ++i) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(i)];
    const bool hit = contactObstacles_.contains(i);
    QColor fill = hit ? pal.contact : pal.obstacle;
    fill.setAlpha(hit ? 110 : 90);
    p.setBrush(fill);
    p.setPen(QPen(hit ? pal.contact.darker(120) : pal.obstacle.darker(130), 1.4));
    if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
      const double r = c->radius * pixelsPerMetre_;
      p.drawEllipse(mapFromWorld(toQ(c->center)), r, r);
    } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      QPolygonF poly;
      for (const auto& q : boxCorners(*b)) poly << mapFromWorld(toQ(q));
      p.drawPolygon(poly);
    } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
      QPolygonF poly;
      for (const auto& q : g->points) poly << mapFromWorld(toQ(q));
      p.drawPolygon(poly);
    }
    if (!o.name.empty()) {
      p.setPen(pal.text);
      const QRectF box = obstacleHitPolygon(i).boundingRect();
      p.drawText(QRectF(box.left(), box.bottom() + 2, std::max(box.width(), 120.0), 16),
                 Qt::AlignLeft | Qt::AlignTop, QString::fromStdString(o.name));
    }
  }

  // ---- tip trails (up to the playback time) and the serpenoid curve
  auto trail = [&](const QVector<QPointF>& points, const QPen& pen) {
    const int n = trailShownCount_ < 0 ? static_cast<int>(points.size())
                                       : std::min(trailShownCount_, static_cast<int>(points.size()));
    if (n < 2) return;
    QPolygonF px(n);
    for (int i = 0; i < n; ++i) px[i] = mapFromWorld(points[i]);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(px);
  };
  trail(desiredTrail_, QPen(pal.desiredTrail, 1.6, Qt::DashLine, Qt::RoundCap));
  trail(actualTrail_, QPen(pal.actualTrail, 1.6, Qt::SolidLine, Qt::RoundCap));
  if (curve_.size() >= 2) {
    QPolygonF px(curve_.size());
    for (int i = 0; i < curve_.size(); ++i) px[i] = mapFromWorld(curve_[i]);
    p.setPen(QPen(pal.curve, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(px);
  }

  // ---- arms: desired ghost, waypoint ghost, actual
  const double widthPx = std::max(3.0, linkWidth_ * pixelsPerMetre_);
  auto toPixels = [&](const QVector<QPointF>& world) {
    QVector<QPointF> px(world.size());
    for (int i = 0; i < world.size(); ++i) px[i] = mapFromWorld(world[i]);
    return px;
  };
  paintArm(p, toPixels(desiredArm_), widthPx, pal.desiredGhost, pal.arm, {}, false);
  const QVector<QPointF> waypointPx = toPixels(waypointArm_);
  paintArm(p, waypointPx, widthPx, pal.waypointGhost, pal.computedTorque, {}, true);
  const QVector<QPointF> actualPx = toPixels(actualArm_);
  paintArm(p, actualPx, widthPx, pal.arm, pal.armOutline, contactLinks_, true);

  // base: a small ground symbol under joint 1
  const QVector<QPointF>& baseArm = !actualArm_.isEmpty() ? actualArm_ : desiredArm_;
  if (!baseArm.isEmpty()) {
    const QPointF b = mapFromWorld(baseArm.front());
    p.setPen(QPen(pal.text, 1.2));
    p.setBrush(pal.background);
    QPolygonF tri;
    tri << b << b + QPointF(-9, 13) << b + QPointF(9, 13);
    p.drawPolygon(tri);
    for (int i = -2; i <= 2; ++i)
      p.drawLine(b + QPointF(4.0 * i + 2, 13), b + QPointF(4.0 * i - 2, 18));
    p.setBrush(Qt::white);
    p.drawEllipse(b, 3.5, 3.5);
  }

  // ---- the waypoint ghost's tip handle and the unreachable target
  if (waypointPx.size() >= 2) {
    const QPointF tip = waypointPx.back();
    p.setPen(QPen(pal.computedTorque.darker(120), 1.5));
    p.setBrush(QColor(255, 255, 255, 220));
    p.drawEllipse(tip, kHandleGrab - 1.0, kHandleGrab - 1.0);
    p.setPen(pal.computedTorque.darker(140));
    p.drawText(tip + QPointF(kHandleGrab + 2, -kHandleGrab), tr("waypoint %1").arg(waypointIndex_ + 1));
    if (unreachable_) {
      const QPointF target = mapFromWorld(unreachableTarget_);
      p.setPen(QPen(pal.contact, 1.6, Qt::DashLine));
      p.drawLine(tip, target);
      p.setPen(QPen(pal.contact, 1.6));
      p.drawLine(target + QPointF(-5, -5), target + QPointF(5, 5));
      p.drawLine(target + QPointF(-5, 5), target + QPointF(5, -5));
      QFont f = font();
      f.setBold(true);
      p.setFont(f);
      // the label on the side of the target away from the nearer widget edge
      const int textWidth = p.fontMetrics().horizontalAdvance(unreachableMessage_);
      const bool left = target.x() + 8 + textWidth > width() - 4;
      p.drawText(target + QPointF(left ? -8.0 - textWidth : 8.0, 18.0), unreachableMessage_);
      p.setFont(font());
    }
  }

  // ---- selection outline and handles
  if (selectedObstacle_ >= 0 && selectedObstacle_ < static_cast<int>(obstacles_.size())) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(selectedObstacle_)];
    p.setPen(QPen(pal.selection, 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    const QPolygonF outline = obstacleHitPolygon(selectedObstacle_);
    p.drawPolygon(outline);
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      const QPointF top = mapFromWorld(toQ(b->center + rotate({0.0, 0.5 * b->size.y()}, b->angle)));
      p.setPen(QPen(pal.selection, 1.0));
      p.drawLine(top, rotateHandlePixel(*b));
    }
    for (const QPointF& h : handlePixels(selectedObstacle_)) drawHandle(p, h);
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) drawHandle(p, rotateHandlePixel(*b), true);
  }

  // ---- tick labels along the bottom and left edges, unit in the corner
  p.setRenderHint(QPainter::Antialiasing, false);
  QFont small = font();
  small.setPointSizeF(std::max(6.0, font().pointSizeF() - 1.0));
  p.setFont(small);
  const QFontMetrics fm(small);
  p.setPen(pal.text);
  for (double x = std::ceil(topLeft.x() / step) * step; x <= bottomRight.x(); x += step) {
    const double px = mapFromWorld({x, 0}).x();
    if (px < 34) continue;
    p.drawText(QPointF(px + 3, height() - 4), tickLabel(x, step));
  }
  for (double y = std::ceil(bottomRight.y() / step) * step; y <= topLeft.y(); y += step) {
    const double py = mapFromWorld({0, y}).y();
    if (py > height() - 18) continue;
    p.drawText(QPointF(3, py - 3), tickLabel(y, step));
  }
  p.drawText(QPointF(3, height() - 4), tr("[m]"));

  // ---- overlay text and legend
  p.setFont(font());
  if (!overlayText_.isEmpty()) {
    const QRect r = p.fontMetrics().boundingRect(QRect(8, 8, width() - 16, height()), Qt::AlignLeft,
                                                 overlayText_);
    p.fillRect(r.adjusted(-4, -2, 4, 2), QColor(255, 255, 255, 200));
    p.drawText(r, Qt::AlignLeft, overlayText_);
  }
  paintLegend(p);
}

void WorkspaceView::paintLegend(QPainter& p) const {
  const ViewPalette& pal = viewPalette();
  struct Entry {
    QString text;
    QPen pen;
  };
  QVector<Entry> entries;
  if (!actualArm_.isEmpty()) entries.push_back({tr("arm"), QPen(pal.arm, 5.0, Qt::SolidLine, Qt::RoundCap)});
  if (!desiredArm_.isEmpty())
    entries.push_back({tr("desired"), QPen(pal.desiredGhost, 5.0, Qt::SolidLine, Qt::RoundCap)});
  if (!waypointArm_.isEmpty())
    entries.push_back({tr("waypoint"), QPen(pal.waypointGhost, 5.0, Qt::SolidLine, Qt::RoundCap)});
  if (!curve_.isEmpty()) entries.push_back({tr("serpenoid curve"), QPen(pal.curve, 1.5)});
  if (!desiredTrail_.isEmpty()) entries.push_back({tr("desired tip"), QPen(pal.desiredTrail, 1.6, Qt::DashLine)});
  if (!actualTrail_.isEmpty()) entries.push_back({tr("actual tip"), QPen(pal.actualTrail, 1.6)});
  if (!contactObstacles_.isEmpty()) entries.push_back({tr("contact"), QPen(pal.contact, 5.0)});
  if (entries.isEmpty()) return;
  const QFontMetrics fm = p.fontMetrics();
  int textWidth = 0;
  for (const Entry& e : entries) textWidth = std::max(textWidth, fm.horizontalAdvance(e.text));
  const int rowH = fm.height() + 2;
  const QRectF box(width() - textWidth - 48, 8, textWidth + 40, rowH * entries.size() + 8);
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setPen(QPen(pal.grid.darker(110), 1.0));
  p.setBrush(QColor(255, 255, 255, 215));
  p.drawRect(box);
  p.setRenderHint(QPainter::Antialiasing, true);
  for (int i = 0; i < entries.size(); ++i) {
    const double y = box.top() + 4 + rowH * (i + 0.5);
    p.setPen(entries[i].pen);
    p.drawLine(QPointF(box.left() + 8, y), QPointF(box.left() + 26, y));
    p.setPen(pal.text);
    p.drawText(QRectF(box.left() + 32, y - rowH / 2.0, textWidth + 4, rowH), Qt::AlignVCenter, entries[i].text);
  }
}

// ---------------------------------------------------------------- geometry in pixels

QPolygonF WorkspaceView::obstacleHitPolygon(int index) const {
  QPolygonF poly;
  const Obstacle& o = obstacles_[static_cast<std::size_t>(index)];
  if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
    constexpr int kSegments = 48;
    for (int i = 0; i < kSegments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kSegments;
      poly << mapFromWorld(toQ(c->center) + c->radius * QPointF(std::cos(a), std::sin(a)));
    }
  } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
    for (const auto& q : boxCorners(*b)) poly << mapFromWorld(toQ(q));
  } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
    for (const auto& q : g->points) poly << mapFromWorld(toQ(q));
  }
  return poly;
}

QVector<QPointF> WorkspaceView::handlePixels(int index) const {
  QVector<QPointF> handles;
  const Obstacle& o = obstacles_[static_cast<std::size_t>(index)];
  if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) {
    handles << mapFromWorld(toQ(c->center) + QPointF(c->radius, 0.0));
  } else if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
    for (const auto& q : boxCorners(*b)) handles << mapFromWorld(toQ(q));
  } else if (const auto* g = std::get_if<PolygonObstacle>(&o.shape)) {
    for (const auto& q : g->points) handles << mapFromWorld(toQ(q));
  }
  return handles;
}

QPointF WorkspaceView::rotateHandlePixel(const BoxObstacle& box) const {
  const Eigen::Vector2d up = rotate({0.0, 1.0}, box.angle);
  const QPointF top = mapFromWorld(toQ(box.center + 0.5 * box.size.y() * up));
  // screen y points down: the world direction `up` is (up.x, −up.y) on screen
  return top + kRotateHandleOffset * QPointF(up.x(), -up.y());
}

int WorkspaceView::obstacleAt(const QPointF& pixel) const {
  // topmost (last drawn) first; a few pixels of tolerance around small shapes
  for (int i = static_cast<int>(obstacles_.size()) - 1; i >= 0; --i) {
    const QPolygonF poly = obstacleHitPolygon(i);
    if (poly.containsPoint(pixel, Qt::OddEvenFill)) return i;
    for (int j = 0; j < poly.size(); ++j)
      if (segmentDistance(pixel, poly[j], poly[(j + 1) % poly.size()]) <= 3.0) return i;
  }
  return -1;
}

// ---------------------------------------------------------------- interaction

namespace {
double pixelDistance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }
}  // namespace

void WorkspaceView::mousePressEvent(QMouseEvent* event) {
  Interaction& in = *interaction_;
  const QPointF pos = event->position();
  in = Interaction{};
  in.pressPixel = in.lastPixel = pos;
  in.pressWorld = mapToWorld(pos);

  if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
    in.mode = Interaction::Mode::Pan;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() != Qt::LeftButton) return;

  // 1. the waypoint ghost's tip handle
  if (waypointArm_.size() >= 2 && pixelDistance(pos, mapFromWorld(waypointArm_.back())) <= kHandleGrab) {
    in.mode = Interaction::Mode::WaypointTip;
    in.tipOffset = waypointArm_.back() - in.pressWorld;
    in.lastTarget = waypointArm_.back();
    in.dragId = nextDragId_++;
    return;
  }
  // 2. handles of the selected obstacle
  if (selectedObstacle_ >= 0 && selectedObstacle_ < static_cast<int>(obstacles_.size())) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(selectedObstacle_)];
    in.obstacle = selectedObstacle_;
    in.before = in.after = o;
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape);
        b && pixelDistance(pos, rotateHandlePixel(*b)) <= kHandleGrab) {
      in.mode = Interaction::Mode::BoxRotate;
    } else {
      const QVector<QPointF> handles = handlePixels(selectedObstacle_);
      for (int h = 0; h < handles.size(); ++h) {
        if (pixelDistance(pos, handles[h]) > kHandleGrab) continue;
        in.vertex = h;
        if (std::holds_alternative<CircleObstacle>(o.shape)) in.mode = Interaction::Mode::CircleRadius;
        if (std::holds_alternative<BoxObstacle>(o.shape)) in.mode = Interaction::Mode::BoxCorner;
        if (std::holds_alternative<PolygonObstacle>(o.shape)) in.mode = Interaction::Mode::PolygonVertex;
        break;
      }
    }
    if (in.mode != Interaction::Mode::None) {
      in.dragId = nextDragId_++;
      return;
    }
  }
  // 3. an obstacle's body: select it and start a move
  const int hit = obstacleAt(pos);
  if (hit >= 0) {
    if (hit != selectedObstacle_) {
      selectedObstacle_ = hit;
      emit obstacleSelected(hit);
      update();
    }
    in.mode = Interaction::Mode::MoveObstacle;
    in.obstacle = hit;
    in.before = in.after = obstacles_[static_cast<std::size_t>(hit)];
    in.dragId = nextDragId_++;
    return;
  }
  // 4. empty space: a click deselects, a drag pans
  in.mode = Interaction::Mode::PendingClick;
}

void WorkspaceView::mouseMoveEvent(QMouseEvent* event) {
  Interaction& in = *interaction_;
  const QPointF pos = event->position();
  const QPointF world = mapToWorld(pos);
  emit cursorMoved(world);

  if (in.mode == Interaction::Mode::None) {
    updateHoverCursor(pos);
    return;
  }
  if (!in.dragging && pixelDistance(pos, in.pressPixel) < kDragThreshold) return;
  in.dragging = true;

  switch (in.mode) {
    case Interaction::Mode::None:
      break;
    case Interaction::Mode::PendingClick:
      in.mode = Interaction::Mode::Pan;
      setCursor(Qt::ClosedHandCursor);
      [[fallthrough]];
    case Interaction::Mode::Pan: {
      const QPointF d = pos - in.lastPixel;
      centre_ -= QPointF(d.x(), -d.y()) / pixelsPerMetre_;
      fittedOnce_ = true;
      update();
      break;
    }
    case Interaction::Mode::WaypointTip:
      in.lastTarget = world + in.tipOffset;
      in.swing = event->modifiers().testFlag(Qt::ShiftModifier);
      emit waypointTipDragged(waypointIndex_, in.lastTarget, in.swing, false, in.dragId);
      break;
    default:
      in.after = draggedObstacle(world, event->modifiers());
      emit obstacleDragged(in.obstacle, in.before, in.after, false, in.dragId);
      break;
  }
  in.lastPixel = pos;
}

Obstacle WorkspaceView::draggedObstacle(const QPointF& world, Qt::KeyboardModifiers modifiers) const {
  const Interaction& in = *interaction_;
  Obstacle o = in.before;
  const Eigen::Vector2d p = toE(world);
  const Eigen::Vector2d delta = p - toE(in.pressWorld);
  switch (in.mode) {
    case Interaction::Mode::MoveObstacle:
      if (auto* c = std::get_if<CircleObstacle>(&o.shape)) c->center += delta;
      if (auto* b = std::get_if<BoxObstacle>(&o.shape)) b->center += delta;
      if (auto* g = std::get_if<PolygonObstacle>(&o.shape))
        for (auto& q : g->points) q += delta;
      break;
    case Interaction::Mode::CircleRadius:
      if (auto* c = std::get_if<CircleObstacle>(&o.shape))
        c->radius = std::max(kMinObstacleSize, (p - c->center).norm());
      break;
    case Interaction::Mode::BoxCorner:
      if (auto* b = std::get_if<BoxObstacle>(&o.shape)) {
        // the centre stays; the corner follows the cursor in the box's own frame
        const Eigen::Vector2d local = rotate(p - b->center, -b->angle);
        b->size = {std::max(kMinObstacleSize, 2.0 * std::abs(local.x())),
                   std::max(kMinObstacleSize, 2.0 * std::abs(local.y()))};
      }
      break;
    case Interaction::Mode::BoxRotate:
      if (auto* b = std::get_if<BoxObstacle>(&o.shape)) {
        // the handle sits on the box's +y axis: angle = atan2(p − c) − π/2
        const Eigen::Vector2d d = p - b->center;
        double angle = wrapAngle(std::atan2(d.y(), d.x()) - 0.5 * std::numbers::pi);
        if (modifiers.testFlag(Qt::ShiftModifier)) {
          constexpr double kSnap = std::numbers::pi / 12.0;  // 15°
          angle = wrapAngle(std::round(angle / kSnap) * kSnap);
        }
        b->angle = angle;
      }
      break;
    case Interaction::Mode::PolygonVertex:
      if (auto* g = std::get_if<PolygonObstacle>(&o.shape);
          g && in.vertex >= 0 && in.vertex < static_cast<int>(g->points.size()))
        g->points[static_cast<std::size_t>(in.vertex)] = p;
      break;
    default:
      break;
  }
  return o;
}

void WorkspaceView::mouseReleaseEvent(QMouseEvent* event) {
  Interaction& in = *interaction_;
  const QPointF world = mapToWorld(event->position());
  switch (in.mode) {
    case Interaction::Mode::PendingClick:
      if (selectedObstacle_ != -1) {
        selectedObstacle_ = -1;
        emit obstacleSelected(-1);
        update();
      }
      break;
    case Interaction::Mode::WaypointTip:
      if (in.dragging) {
        in.lastTarget = world + in.tipOffset;
        in.swing = event->modifiers().testFlag(Qt::ShiftModifier);
        emit waypointTipDragged(waypointIndex_, in.lastTarget, in.swing, true, in.dragId);
      }
      break;
    case Interaction::Mode::MoveObstacle:
    case Interaction::Mode::CircleRadius:
    case Interaction::Mode::BoxCorner:
    case Interaction::Mode::BoxRotate:
    case Interaction::Mode::PolygonVertex:
      if (in.dragging) {
        in.after = draggedObstacle(world, event->modifiers());
        emit obstacleDragged(in.obstacle, in.before, in.after, true, in.dragId);
      }
      break;
    default:
      break;
  }
  in = Interaction{};
  updateHoverCursor(event->position());
}

void WorkspaceView::mouseDoubleClickEvent(QMouseEvent* event) {
  // a double-click on empty space fits the view; elsewhere it is a second press
  if (event->button() == Qt::LeftButton && obstacleAt(event->position()) < 0 &&
      !(waypointArm_.size() >= 2 &&
        pixelDistance(event->position(), mapFromWorld(waypointArm_.back())) <= kHandleGrab)) {
    fitToScene();
    return;
  }
  mousePressEvent(event);
}

void WorkspaceView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0.0) return;
  const QPointF pos = event->position();
  const QPointF anchor = mapToWorld(pos);
  pixelsPerMetre_ = std::clamp(pixelsPerMetre_ * std::pow(kZoomPerNotch, notches), kMinPixelsPerMetre,
                               kMaxPixelsPerMetre);
  // keep `anchor` under the cursor: pos = W/2 + (anchor − centre)·s (y flipped)
  centre_ = QPointF(anchor.x() - (pos.x() - width() / 2.0) / pixelsPerMetre_,
                    anchor.y() + (pos.y() - height() / 2.0) / pixelsPerMetre_);
  fittedOnce_ = true;
  update();
  event->accept();
}

void WorkspaceView::keyPressEvent(QKeyEvent* event) {
  const bool hasSelection = selectedObstacle_ >= 0 && selectedObstacle_ < static_cast<int>(obstacles_.size());
  if (event->key() == Qt::Key_F && event->modifiers() == Qt::NoModifier) {
    fitToScene();
  } else if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && hasSelection) {
    emit deleteObstacleRequested(selectedObstacle_);
  } else if (event->key() == Qt::Key_D && event->modifiers() == Qt::ControlModifier && hasSelection) {
    emit duplicateObstacleRequested(selectedObstacle_);
  } else if (event->key() == Qt::Key_Escape && hasSelection) {
    selectedObstacle_ = -1;
    emit obstacleSelected(-1);
    update();
  } else if (event->key() == Qt::Key_Plus || event->key() == Qt::Key_Minus) {
    const double f = event->key() == Qt::Key_Plus ? kZoomPerNotch : 1.0 / kZoomPerNotch;
    setView(centre_, pixelsPerMetre_ * f);
  } else {
    QWidget::keyPressEvent(event);
  }
}

void WorkspaceView::leaveEvent(QEvent* event) {
  unsetCursor();
  QWidget::leaveEvent(event);
}

void WorkspaceView::resizeEvent(QResizeEvent* event) { QWidget::resizeEvent(event); }

void WorkspaceView::updateHoverCursor(const QPointF& pos) {
  if (waypointArm_.size() >= 2 && pixelDistance(pos, mapFromWorld(waypointArm_.back())) <= kHandleGrab) {
    setCursor(Qt::CrossCursor);
    return;
  }
  if (selectedObstacle_ >= 0 && selectedObstacle_ < static_cast<int>(obstacles_.size())) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(selectedObstacle_)];
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape);
        b && pixelDistance(pos, rotateHandlePixel(*b)) <= kHandleGrab) {
      setCursor(Qt::PointingHandCursor);
      return;
    }
    for (const QPointF& h : handlePixels(selectedObstacle_))
      if (pixelDistance(pos, h) <= kHandleGrab) {
        setCursor(Qt::SizeAllCursor);
        return;
      }
  }
  if (obstacleAt(pos) >= 0)
    setCursor(Qt::OpenHandCursor);
  else
    unsetCursor();
}

}  // namespace posturelab::widgets
