#include "widgets/posture_space_view.hpp"

#include <QVBoxLayout>
#include <qcustomplot.h>

namespace posturelab::widgets {

struct PostureSpaceView::Impl {};

PostureSpaceView::PostureSpaceView(QWidget* parent)
    : QWidget(parent), impl_(std::make_unique<Impl>()) {
  plot_ = new QCustomPlot(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
}

PostureSpaceView::~PostureSpaceView() = default;

void PostureSpaceView::setWaypoints(const std::vector<Posture>& waypoints) { waypoints_ = waypoints; }
void PostureSpaceView::setPath(const std::vector<Posture>&) {}
void PostureSpaceView::setPlaybackPostures(const Posture&, const Posture&) {}
void PostureSpaceView::setPlaybackMarkersVisible(bool) {}
void PostureSpaceView::setObstacleMap(const PostureSliceGrid&) {}
void PostureSpaceView::setSelectedWaypoint(int k) { selected_ = k; }
QPointF PostureSpaceView::pixelOf(const Posture&, Panel) const { return {}; }
void PostureSpaceView::resetView() {}
bool PostureSpaceView::eventFilter(QObject* watched, QEvent* event) {
  return QWidget::eventFilter(watched, event);
}

}  // namespace posturelab::widgets
