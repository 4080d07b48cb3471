// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/workspace_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "posturelab/core/plane_math.hpp"
#include "widgets/view_palette.hpp"
#include "widgets/workspace_painter.hpp"

namespace posturelab::widgets {

namespace {

/// Cursor travel before a press becomes a drag [px].
constexpr double kDragThreshold = 2.0;
/// Smallest circle radius and box side a drag may produce [m].
constexpr double kMinObstacleSize = 1e-3;
/// Zoom per wheel notch (120 units of angleDelta).
constexpr double kZoomPerNotch = 1.2;
/// Limits of the zoom [px/m].
constexpr double kMinPixelsPerMetre = 1.0;
constexpr double kMaxPixelsPerMetre = 1e6;

Eigen::Vector2d toE(const QPointF& p) { return {p.x(), p.y()}; }

/// Rotates v by angle [rad] counter-clockwise.
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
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
  setAccessibleName(tr("Workspace"));
  setAccessibleDescription(tr("The arm, its desired ghost, the serpenoid curve, the tip trails and the obstacles "
                              "in metres. Drag obstacles and their handles, drag a waypoint's tip, wheel to zoom, "
                              "right-drag to pan."));
  frame_.colours = viewPaletteFor(palette());
  followPalette(this, [this] {
    frame_.colours = viewPaletteFor(palette());
    update();
  });
}

WorkspaceView::~WorkspaceView() = default;

void WorkspaceView::setActualArm(const QVector<QPointF>& joints) {
  frame_.actualArm = joints;
  update();
}

void WorkspaceView::setDesiredArm(const QVector<QPointF>& joints) {
  frame_.desiredArm = joints;
  update();
}

void WorkspaceView::setLinkWidth(double width) {
  if (width > 0.0 && std::isfinite(width)) frame_.linkWidth = width;
  update();
}

void WorkspaceView::setCurve(const QVector<QPointF>& curve) {
  frame_.curve = curve;
  update();
}

void WorkspaceView::setTipTrails(const QVector<QPointF>& desired, const QVector<QPointF>& actual) {
  frame_.desiredTrail = desired;
  frame_.actualTrail = actual;
  update();
}

void WorkspaceView::setTrailShownCount(int count) {
  if (count == frame_.trailShownCount) return;
  frame_.trailShownCount = count;
  update();
}

void WorkspaceView::setObstacles(const std::vector<Obstacle>& obstacles) {
  frame_.obstacles = obstacles;
  if (chrome_.selectedObstacle >= static_cast<int>(frame_.obstacles.size())) chrome_.selectedObstacle = -1;
  update();
}

void WorkspaceView::setContacts(const QVector<int>& obstacleIndices, const QVector<int>& linkIndices) {
  frame_.contactObstacles = obstacleIndices;
  frame_.contactLinks = linkIndices;
  update();
}

void WorkspaceView::setContactPoints(const QVector<WorkspaceContact>& points, double arrowScale) {
  frame_.contactPoints = points;
  if (arrowScale > 0.0 && std::isfinite(arrowScale)) frame_.contactArrowScale = arrowScale;
  update();
}

void WorkspaceView::setBanner(const QString& text) {
  frame_.bannerText = text;
  update();
}

void WorkspaceView::setWaypointGhost(int k, const QVector<QPointF>& joints) {
  chrome_.waypointIndex = joints.size() >= 2 ? k : -1;
  frame_.waypointArm = chrome_.waypointIndex >= 0 ? joints : QVector<QPointF>();
  chrome_.unreachable = false;
  update();
}

void WorkspaceView::setUnreachableTarget(const QPointF& target, const QString& message) {
  chrome_.unreachable = true;
  chrome_.unreachableTarget = target;
  chrome_.unreachableMessage = message.isEmpty() ? tr("out of reach") : message;
  update();
}

void WorkspaceView::clearUnreachableTarget() {
  chrome_.unreachable = false;
  update();
}

void WorkspaceView::setPlaybackFrame(const WorkspaceFrame& frame) {
  frame_.actualArm = frame.actualArm;
  frame_.desiredArm = frame.desiredArm;
  frame_.curve = frame.curve;
  frame_.desiredTrail = frame.desiredTrail;
  frame_.actualTrail = frame.actualTrail;
  frame_.trailShownCount = frame.trailShownCount;
  frame_.contactObstacles = frame.contactObstacles;
  frame_.contactLinks = frame.contactLinks;
  frame_.contactPoints = frame.contactPoints;
  if (frame.contactArrowScale > 0.0 && std::isfinite(frame.contactArrowScale))
    frame_.contactArrowScale = frame.contactArrowScale;
  update();
}

void WorkspaceView::setDrawnTipPath(const QVector<QPointF>& points, bool failed) {
  frame_.drawnTipPath = points;
  frame_.drawnTipPathFailed = failed;
  update();
}

void WorkspaceView::setOverlayText(const QString& text) {
  frame_.overlayText = text;
  update();
}

void WorkspaceView::setView(const QPointF& centre, double pixelsPerMetre) {
  showView(centre, pixelsPerMetre);
  followsFit_ = false;
}

void WorkspaceView::showView(const QPointF& centre, double pixelsPerMetre) {
  centre_ = centre;
  pixelsPerMetre_ = std::clamp(pixelsPerMetre, kMinPixelsPerMetre, kMaxPixelsPerMetre);
  fittedOnce_ = true;
  update();
}

WorkspaceTransform WorkspaceView::viewTransform() const {
  return {centre_, pixelsPerMetre_, QSizeF(width(), height())};
}

QPointF WorkspaceView::mapToWorld(const QPointF& pixel) const { return viewTransform().toWorld(pixel); }

QPointF WorkspaceView::mapFromWorld(const QPointF& world) const { return viewTransform().toPixel(world); }

QRectF WorkspaceView::sceneBounds() const { return workspaceBounds(frame_); }

void WorkspaceView::fitToScene() {
  const WorkspaceTransform fitted = fitWorkspace(sceneBounds(), QSizeF(std::max(1, width()), std::max(1, height())));
  showView(fitted.centre, fitted.pixelsPerMetre);
  followsFit_ = true;
}

void WorkspaceView::setSelectedObstacle(int index) {
  chrome_.selectedObstacle = (index >= 0 && index < static_cast<int>(frame_.obstacles.size())) ? index : -1;
  update();
}

// ---------------------------------------------------------------- painting

void WorkspaceView::paintEvent(QPaintEvent* /*event*/) {
  if (!fittedOnce_ && (!frame_.actualArm.isEmpty() || !frame_.desiredArm.isEmpty() || !frame_.obstacles.empty()))
    fitToScene();
  // The background (grid, axes, reach circle) changes only with the view, the palette and the
  // arm: kept as a picture, so that an obstacle drag repaints only what is drawn over it.
  const WorkspaceTransform view = viewTransform();
  const WorkspaceBackgroundKey key = workspaceBackgroundKey(frame_, view);
  const qreal ratio = devicePixelRatioF();
  if (!backgroundKey_ || *backgroundKey_ != key || background_.devicePixelRatio() != ratio) {
    background_ = QPixmap((QSizeF(view.size) * ratio).toSize());
    background_.setDevicePixelRatio(ratio);
    QPainter picture(&background_);
    paintWorkspaceBackground(picture, frame_, view);
    backgroundKey_ = key;
  }
  QPainter p(this);
  p.drawPixmap(0, 0, background_);
  paintWorkspace(p, frame_, view, font(), &chrome_, true);
}

// ---------------------------------------------------------------- geometry in pixels

QPolygonF WorkspaceView::obstacleHitPolygon(int index) const {
  return obstacleOutline(frame_.obstacles[static_cast<std::size_t>(index)], viewTransform());
}

QVector<QPointF> WorkspaceView::handlePixels(int index) const {
  return obstacleHandles(frame_.obstacles[static_cast<std::size_t>(index)], viewTransform());
}

QPointF WorkspaceView::rotateHandlePixel(const BoxObstacle& box) const {
  return boxRotateHandle(box, viewTransform());
}

int WorkspaceView::obstacleAt(const QPointF& pixel) const {
  // topmost (last drawn) first; a few pixels of tolerance around small shapes
  for (int i = static_cast<int>(frame_.obstacles.size()) - 1; i >= 0; --i) {
    const QPolygonF poly = obstacleHitPolygon(i);
    if (poly.containsPoint(pixel, Qt::OddEvenFill)) return i;
    for (int j = 0; j < poly.size(); ++j)
      if (distanceToSegment(toE(pixel), toE(poly[j]), toE(poly[(j + 1) % poly.size()])) <= 3.0) return i;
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
  if (frame_.waypointArm.size() >= 2 && pixelDistance(pos, mapFromWorld(frame_.waypointArm.back())) <= kHandleGrab) {
    in.mode = Interaction::Mode::WaypointTip;
    in.tipOffset = frame_.waypointArm.back() - in.pressWorld;
    in.lastTarget = frame_.waypointArm.back();
    in.dragId = nextDragId_++;
    return;
  }
  // 2. handles of the selected obstacle
  if (chrome_.selectedObstacle >= 0 && chrome_.selectedObstacle < static_cast<int>(frame_.obstacles.size())) {
    const Obstacle& o = frame_.obstacles[static_cast<std::size_t>(chrome_.selectedObstacle)];
    in.obstacle = chrome_.selectedObstacle;
    in.before = in.after = o;
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape);
        b && pixelDistance(pos, rotateHandlePixel(*b)) <= kHandleGrab) {
      in.mode = Interaction::Mode::BoxRotate;
    } else {
      const QVector<QPointF> handles = handlePixels(chrome_.selectedObstacle);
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
    if (hit != chrome_.selectedObstacle) {
      chrome_.selectedObstacle = hit;
      emit obstacleSelected(hit);
      update();
    }
    in.mode = Interaction::Mode::MoveObstacle;
    in.obstacle = hit;
    in.before = in.after = frame_.obstacles[static_cast<std::size_t>(hit)];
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
      followsFit_ = false;
      update();
      break;
    }
    case Interaction::Mode::WaypointTip:
      in.lastTarget = world + in.tipOffset;
      in.swing = event->modifiers().testFlag(Qt::ShiftModifier);
      emit waypointTipDragged(chrome_.waypointIndex, in.lastTarget, in.swing, false, in.dragId);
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
      if (chrome_.selectedObstacle != -1) {
        chrome_.selectedObstacle = -1;
        emit obstacleSelected(-1);
        update();
      }
      break;
    case Interaction::Mode::WaypointTip:
      if (in.dragging) {
        in.lastTarget = world + in.tipOffset;
        in.swing = event->modifiers().testFlag(Qt::ShiftModifier);
        emit waypointTipDragged(chrome_.waypointIndex, in.lastTarget, in.swing, true, in.dragId);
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
      !(frame_.waypointArm.size() >= 2 &&
        pixelDistance(event->position(), mapFromWorld(frame_.waypointArm.back())) <= kHandleGrab)) {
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
  followsFit_ = false;
  update();
  event->accept();
}

void WorkspaceView::keyPressEvent(QKeyEvent* event) {
  const bool hasSelection = chrome_.selectedObstacle >= 0 && chrome_.selectedObstacle < static_cast<int>(frame_.obstacles.size());
  if (event->key() == Qt::Key_F && event->modifiers() == Qt::NoModifier) {
    fitToScene();
  } else if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && hasSelection) {
    emit deleteObstacleRequested(chrome_.selectedObstacle);
  } else if (event->key() == Qt::Key_D && event->modifiers() == Qt::ControlModifier && hasSelection) {
    emit duplicateObstacleRequested(chrome_.selectedObstacle);
  } else if (event->key() == Qt::Key_Escape && hasSelection) {
    chrome_.selectedObstacle = -1;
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

void WorkspaceView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // until the user zooms or pans, the scene keeps filling the view
  if (fittedOnce_ && followsFit_) fitToScene();
}

void WorkspaceView::updateHoverCursor(const QPointF& pos) {
  if (frame_.waypointArm.size() >= 2 && pixelDistance(pos, mapFromWorld(frame_.waypointArm.back())) <= kHandleGrab) {
    setCursor(Qt::CrossCursor);
    return;
  }
  if (chrome_.selectedObstacle >= 0 && chrome_.selectedObstacle < static_cast<int>(frame_.obstacles.size())) {
    const Obstacle& o = frame_.obstacles[static_cast<std::size_t>(chrome_.selectedObstacle)];
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape);
        b && pixelDistance(pos, rotateHandlePixel(*b)) <= kHandleGrab) {
      setCursor(Qt::PointingHandCursor);
      return;
    }
    for (const QPointF& h : handlePixels(chrome_.selectedObstacle))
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
