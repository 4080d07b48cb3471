#include "widgets/workspace_view.hpp"

#include <QPainter>

namespace posturelab::widgets {

struct WorkspaceView::Interaction {};

WorkspaceView::WorkspaceView(QWidget* parent)
    : QWidget(parent), interaction_(std::make_unique<Interaction>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
}

WorkspaceView::~WorkspaceView() = default;

void WorkspaceView::setActualArm(const QVector<QPointF>& joints) { actualArm_ = joints; update(); }
void WorkspaceView::setDesiredArm(const QVector<QPointF>& joints) { desiredArm_ = joints; update(); }
void WorkspaceView::setLinkWidth(double width) { linkWidth_ = width; update(); }
void WorkspaceView::setCurve(const QVector<QPointF>& curve) { curve_ = curve; update(); }
void WorkspaceView::setTipTrails(const QVector<QPointF>& desired, const QVector<QPointF>& actual) {
  desiredTrail_ = desired;
  actualTrail_ = actual;
  update();
}
void WorkspaceView::setTrailShownCount(int count) { trailShownCount_ = count; update(); }
void WorkspaceView::setObstacles(const std::vector<Obstacle>& obstacles) { obstacles_ = obstacles; update(); }
void WorkspaceView::setContacts(const QVector<int>& obstacleIndices, const QVector<int>& linkIndices) {
  contactObstacles_ = obstacleIndices;
  contactLinks_ = linkIndices;
  update();
}
void WorkspaceView::setWaypointGhost(int k, const QVector<QPointF>& joints) {
  waypointIndex_ = k;
  waypointArm_ = joints;
  unreachable_ = false;
  update();
}
void WorkspaceView::setUnreachableTarget(const QPointF& target, const QString& message) {
  unreachable_ = true;
  unreachableTarget_ = target;
  unreachableMessage_ = message;
  update();
}
void WorkspaceView::clearUnreachableTarget() { unreachable_ = false; update(); }
void WorkspaceView::setOverlayText(const QString& text) { overlayText_ = text; update(); }

void WorkspaceView::setView(const QPointF& centre, double pixelsPerMetre) {
  centre_ = centre;
  pixelsPerMetre_ = pixelsPerMetre;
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

QRectF WorkspaceView::sceneBounds() const { return {-0.1, -0.5, 1.0, 1.0}; }

void WorkspaceView::fitToScene() {}
void WorkspaceView::setSelectedObstacle(int index) { selectedObstacle_ = index; update(); }

void WorkspaceView::paintEvent(QPaintEvent*) {}
void WorkspaceView::resizeEvent(QResizeEvent*) {}
void WorkspaceView::mousePressEvent(QMouseEvent*) {}
void WorkspaceView::mouseMoveEvent(QMouseEvent*) {}
void WorkspaceView::mouseReleaseEvent(QMouseEvent*) {}
void WorkspaceView::mouseDoubleClickEvent(QMouseEvent*) {}
void WorkspaceView::wheelEvent(QWheelEvent*) {}
void WorkspaceView::keyPressEvent(QKeyEvent*) {}
void WorkspaceView::leaveEvent(QEvent*) {}

}  // namespace posturelab::widgets
