// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/curve_pen.hpp"
#include "widgets/posture_space_view.hpp"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "widgets/live_plot.hpp"
#include "widgets/spaced_ticker.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::widgets {

namespace {

/// How near the cursor must be to a waypoint marker to grab it [px].
constexpr double kGrabRadius = 9.0;
/// Cursor travel before a press becomes a drag [px].
constexpr double kDragThreshold = 2.0;
/// Relative margin around the data when fitting.
constexpr double kFitMargin = 0.14;
/// Smallest span an axis is fitted to [rad].
constexpr double kMinSpan = 0.2;

/// The two posture coordinates a panel shows: (horizontal, vertical).
constexpr std::array<std::array<int, 2>, 3> kPanelCoords{{{kA1, kA2}, {kA1, kAlpha0}, {kAlpha0, kA2}}};

QString coordinateLabel(int coordinate) {
  switch (coordinate) {
    case kA1: return QStringLiteral("a₁ [rad]");
    case kA2: return QStringLiteral("a₂ [rad]");
    default: return QStringLiteral("α₀ [rad]");
  }
}

double pixelDistance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

}  // namespace

/// Everything drawn in one panel.
struct PanelItems {
  QCPAxisRect* rect = nullptr;
  QCPCurve* path = nullptr;
  QCPCurve* waypoints = nullptr;
  QCPCurve* selected = nullptr;
  QCPCurve* desired = nullptr;
  QCPCurve* actual = nullptr;
  QCPItemStraightLine* slice = nullptr;  ///< α0 of the map slice (panels 1 and 2)
  QVector<QCPItemText*> labels;
};

struct PostureSpaceView::Impl {
  std::array<PanelItems, 3> panels;
  QCPColorMap* map = nullptr;
  QCPLayer* mapLayer = nullptr;  ///< holds only the map (buffered)
  std::array<QCPGraph*, 3> swatches{};  ///< legend entries: free, obstacle, self-intersecting
  std::vector<Posture> path;
  bool markersVisible = false;
  bool hasMap = false;
  PostureSliceSpec mapSpec;  ///< the grid of the map shown (when hasMap)
  // drag state
  int dragWaypoint = -1;
  int dragPanel = -1;
  bool dragging = false;
  bool pressOnEmpty = false;
  QPointF pressPixel;
  Posture dragBefore = Posture::Zero();
  Posture dragAfter = Posture::Zero();
  int dragId = 0;
  int nextDragId = 1;
};

PostureSpaceView::PostureSpaceView(QWidget* parent)
    : QWidget(parent), impl_(std::make_unique<Impl>()) {
  plot_ = new QCustomPlot(this);
  plot_->setFocusPolicy(Qt::StrongFocus);
  setAccessibleName(tr("Posture space"));
  setAccessibleDescription(tr("Three linked projections of the posture space (a1, a2, alpha0) with the path, the "
                              "waypoints, the desired and actual posture and the obstacle map of one alpha0 slice."));
  plot_->setAccessibleName(tr("Posture space panels"));
  plot_->setAccessibleDescription(tr("Drag a waypoint marker to move it, double-click to insert one, Delete removes "
                                     "the selected one, F fits the view."));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setAntialiasedElements(QCP::aePlottables | QCP::aeItems);
  plot_->setNoAntialiasingOnDrag(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);

  // ---- layout: a1–a2 top-left, a1–α0 below it, α0–a2 to its right, legend bottom-right
  QCPAxisRect* top = plot_->axisRect();
  top->insetLayout()->take(plot_->legend);
  auto* below = new QCPAxisRect(plot_);
  auto* right = new QCPAxisRect(plot_);
  plot_->plotLayout()->addElement(1, 0, below);
  plot_->plotLayout()->addElement(0, 1, right);
  plot_->plotLayout()->addElement(1, 1, plot_->legend);
  plot_->plotLayout()->setColumnStretchFactors({2.0, 1.0});
  plot_->plotLayout()->setRowStretchFactors({2.0, 1.0});
  plot_->legend->setVisible(true);
  plot_->legend->setBorderPen(Qt::NoPen);
  plot_->legend->setBrush(Qt::NoBrush);
  plot_->legend->setMargins(QMargins(14, 8, 4, 4));
  plot_->legend->setRowSpacing(0);
  auto* columnGroup = new QCPMarginGroup(plot_);
  top->setMarginGroup(QCP::msLeft | QCP::msRight, columnGroup);
  below->setMarginGroup(QCP::msLeft | QCP::msRight, columnGroup);
  auto* rowGroup = new QCPMarginGroup(plot_);
  top->setMarginGroup(QCP::msTop | QCP::msBottom, rowGroup);
  right->setMarginGroup(QCP::msTop | QCP::msBottom, rowGroup);

  const std::array<QCPAxisRect*, 3> rects{top, below, right};
  for (int panel = 0; panel < 3; ++panel) {
    PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
    items.rect = rects[static_cast<std::size_t>(panel)];
    QCPAxis* x = items.rect->axis(QCPAxis::atBottom);
    QCPAxis* y = items.rect->axis(QCPAxis::atLeft);
    x->setLabel(coordinateLabel(kPanelCoords[static_cast<std::size_t>(panel)][0]));
    y->setLabel(coordinateLabel(kPanelCoords[static_cast<std::size_t>(panel)][1]));
    for (QCPAxis* a : {x, y}) a->setRange(-1.0, 1.0);
  }
  // horizontal ticks as dense as their labels allow at the panel's width (the α₀–a₂ panel is narrow)
  for (QCPAxisRect* rect : rects) useSpacedTicker(rect->axis(QCPAxis::atBottom));
  // shared axes: a1 of panels 0 and 1, a2 of panels 0 and 2, α0 of panels 1 and 2
  auto link = [](QCPAxis* a, QCPAxis* b) {
    QObject::connect(a, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), b,
                     [b](const QCPRange& r) { if (b->range() != r) b->setRange(r); });
    QObject::connect(b, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), a,
                     [a](const QCPRange& r) { if (a->range() != r) a->setRange(r); });
  };
  link(top->axis(QCPAxis::atBottom), below->axis(QCPAxis::atBottom));
  link(top->axis(QCPAxis::atLeft), right->axis(QCPAxis::atLeft));
  link(below->axis(QCPAxis::atLeft), right->axis(QCPAxis::atBottom));

  // ---- the obstacle map under the a1–a2 panel
  impl_->map = new QCPColorMap(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
  impl_->map->setInterpolate(false);
  impl_->map->setTightBoundary(false);
  impl_->map->setDataRange(QCPRange(1.0, 2.0));
  impl_->map->setVisible(false);
  impl_->map->removeFromLegend();
  // On a layer of its own with its own paint buffer, just under the curves: a new map of the
  // same slice (each obstacle edit of a drag) redraws that buffer alone, not the three panels.
  plot_->addLayer(QStringLiteral("obstacleMap"), plot_->layer(QStringLiteral("main")), QCustomPlot::limBelow);
  impl_->mapLayer = plot_->layer(QStringLiteral("obstacleMap"));
  impl_->mapLayer->setMode(QCPLayer::lmBuffered);
  impl_->map->setLayer(impl_->mapLayer);

  // ---- curves per panel; only panel 0's go to the legend
  for (int panel = 0; panel < 3; ++panel) {
    PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
    QCPAxis* x = items.rect->axis(QCPAxis::atBottom);
    QCPAxis* y = items.rect->axis(QCPAxis::atLeft);
    auto curve = [&](const QString& name, QCPCurve::LineStyle line) {
      auto* c = new QCPCurve(x, y);
      c->setName(name);
      c->setLineStyle(line);
      if (panel != 0) c->removeFromLegend();
      return c;
    };
    items.path = curve(tr("path η(z)"), QCPCurve::lsLine);
    items.waypoints = curve(tr("waypoints"), QCPCurve::lsNone);
    items.selected = curve(tr("selected"), QCPCurve::lsNone);
    items.selected->removeFromLegend();
    items.desired = curve(tr("desired λ_d(t)"), QCPCurve::lsNone);
    items.actual = curve(tr("actual λ(t)"), QCPCurve::lsNone);
    items.desired->setVisible(false);
    items.actual->setVisible(false);
    if (panel != 0) {
      items.slice = new QCPItemStraightLine(plot_);
      items.slice->setClipAxisRect(items.rect);
      for (QCPItemPosition* position : {items.slice->point1, items.slice->point2}) {
        position->setAxisRect(items.rect);
        position->setAxes(x, y);
      }
      items.slice->setVisible(false);
    }
  }
  // legend entries for the map states: empty graphs that only carry a swatch
  auto swatch = [&](const QString& name) {
    auto* g = plot_->addGraph(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
    g->setName(name);
    g->setPen(Qt::NoPen);
    g->setLineStyle(QCPGraph::lsNone);
    return g;
  };
  impl_->swatches = {swatch(tr("free")), swatch(tr("obstacle")), swatch(tr("self-intersecting"))};
  plot_->legend->setFillOrder(QCPLayoutGrid::foRowsFirst);

  applyColours();
  followPalette(plot_, [this] {
    applyColours();
    plot_->replot(QCustomPlot::rpQueuedReplot);
  });
  plot_->installEventFilter(this);
  resetView();
}

void PostureSpaceView::applyColours() {
  const ViewPalette pal = viewPaletteFor(plot_->palette());
  stylePlotColours(plot_);
  QCPColorGradient gradient;
  gradient.clearColorStops();
  gradient.setColorStopAt(0.0, pal.mapObstacle);
  gradient.setColorStopAt(1.0, pal.mapSelfIntersecting);
  gradient.setLevelCount(2);
  gradient.setNanHandling(QCPColorGradient::nhTransparent);
  impl_->map->setGradient(gradient);
  for (PanelItems& items : impl_->panels) {
    items.path->setPen(curvePen(pal.curve));
    items.path->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssNone));
    items.waypoints->setPen(QPen(pal.emphasised(pal.computedTorque, 110), 1.5));
    items.waypoints->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle,
                                                     pal.emphasised(pal.computedTorque, 130), pal.paper, 10));
    items.selected->setPen(QPen(pal.selection, 2.0));
    items.selected->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(pal.selection, 2.5),
                                                    QBrush(pal.dark ? pal.selection.darker(170)
                                                                    : pal.selection.lighter(170)),
                                                    14));
    items.desired->setPen(curvePen(pal.emphasised(pal.curve, 130)));
    items.desired->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle,
                                                   QPen(pal.emphasised(pal.curve), 2.0), QBrush(pal.paper), 12));
    items.actual->setPen(curvePen(pal.arm));
    items.actual->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, pal.arm, 8));
    if (items.slice) items.slice->setPen(curvePen(pal.neutral, Qt::DashLine));
    for (QCPItemText* label : items.labels) label->setColor(pal.emphasised(pal.computedTorque, 150));
  }
  const std::array<QColor, 3> swatchColours{pal.paper, pal.mapObstacle, pal.mapSelfIntersecting};
  for (std::size_t k = 0; k < impl_->swatches.size(); ++k)
    impl_->swatches[k]->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare,
                                                        k == 0 ? pal.axis : pal.emphasised(swatchColours[k], 115),
                                                        swatchColours[k], 10));
}

PostureSpaceView::~PostureSpaceView() = default;

void PostureSpaceView::setWaypoints(const std::vector<Posture>& waypoints) {
  waypoints_ = waypoints;
  if (selected_ >= static_cast<int>(waypoints_.size())) selected_ = -1;
  const ViewPalette pal = viewPaletteFor(plot_->palette());
  for (int panel = 0; panel < 3; ++panel) {
    PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
    const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
    QVector<double> t, x, y;
    for (std::size_t k = 0; k < waypoints_.size(); ++k) {
      t << static_cast<double>(k);
      x << waypoints_[k][cx];
      y << waypoints_[k][cy];
    }
    items.waypoints->setData(t, x, y, true);
    // number labels next to the markers
    while (items.labels.size() > static_cast<int>(waypoints_.size())) {
      plot_->removeItem(items.labels.back());
      items.labels.pop_back();
    }
    while (items.labels.size() < static_cast<int>(waypoints_.size())) {
      auto* label = new QCPItemText(plot_);
      label->setClipAxisRect(items.rect);
      label->position->setAxisRect(items.rect);
      label->position->setAxes(items.rect->axis(QCPAxis::atBottom), items.rect->axis(QCPAxis::atLeft));
      label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
      label->setPadding(QMargins(7, 0, 0, 4));
      label->setColor(pal.emphasised(pal.computedTorque, 150));
      items.labels.push_back(label);
    }
    for (int k = 0; k < items.labels.size(); ++k) {
      items.labels[k]->position->setCoords(x[k], y[k]);
      items.labels[k]->setText(QString::number(k + 1));
    }
  }
  refitIfNeeded();
  setSelectedWaypoint(selected_);
}

void PostureSpaceView::setPath(const std::vector<Posture>& samples) {
  impl_->path = samples;
  for (int panel = 0; panel < 3; ++panel) {
    const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
    QVector<double> t, x, y;
    t.reserve(static_cast<int>(samples.size()));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      t << static_cast<double>(i);
      x << samples[i][cx];
      y << samples[i][cy];
    }
    impl_->panels[static_cast<std::size_t>(panel)].path->setData(t, x, y, true);
  }
  refitIfNeeded();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

bool PostureSpaceView::showsAllData() const {
  // a1 and a2 from the a1–a2 panel, α0 from the a1–α0 panel (the linked axes agree)
  const std::array<QCPRange, 3> ranges{impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atBottom)->range(),
                                       impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atLeft)->range(),
                                       impl_->panels[kPanelA1Alpha0].rect->axis(QCPAxis::atLeft)->range()};
  auto inside = [&ranges](const Posture& p) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = p[static_cast<int>(c)];
      if (std::isfinite(v) && (v < ranges[c].lower || v > ranges[c].upper)) return false;
    }
    return true;
  };
  return std::all_of(waypoints_.begin(), waypoints_.end(), inside) &&
         std::all_of(impl_->path.begin(), impl_->path.end(), inside);
}

void PostureSpaceView::refitIfNeeded() {
  if (impl_->dragWaypoint >= 0) return;  // the user's own drag: the view stays put under the cursor
  if (!showsAllData()) resetView();
}

void PostureSpaceView::setPlaybackPostures(const Posture& desired, const Posture& actual) {
  impl_->markersVisible = true;
  for (int panel = 0; panel < 3; ++panel) {
    PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
    const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
    items.desired->setData({0.0}, {desired[cx]}, {desired[cy]}, true);
    items.actual->setData({0.0}, {actual[cx]}, {actual[cy]}, true);
    items.desired->setVisible(true);
    items.actual->setVisible(true);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PostureSpaceView::setPlaybackMarkersVisible(bool visible) {
  impl_->markersVisible = visible;
  for (PanelItems& items : impl_->panels) {
    items.desired->setVisible(visible && !items.desired->data()->isEmpty());
    items.actual->setVisible(visible && !items.actual->data()->isEmpty());
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PostureSpaceView::setObstacleMap(const PostureSlice& slice) {
  const PostureSliceSpec& grid = slice.spec;
  const bool valid = grid.a1Count > 0 && grid.a2Count > 0 &&
                     slice.cells.size() == static_cast<std::size_t>(grid.a1Count) * static_cast<std::size_t>(grid.a2Count);
  // Only the map's cells change (the slice line and the label stay): redraw its layer alone.
  const bool onlyCells = valid && impl_->hasMap && impl_->mapSpec.alpha0 == grid.alpha0;
  impl_->hasMap = valid;
  impl_->map->setVisible(valid);
  for (int panel = 1; panel < 3; ++panel)
    impl_->panels[static_cast<std::size_t>(panel)].slice->setVisible(valid);
  if (valid) {
    impl_->mapSpec = grid;
    auto* data = impl_->map->data();
    data->setSize(grid.a1Count, grid.a2Count);
    data->setRange(QCPRange(grid.a1Min, grid.a1Max), QCPRange(grid.a2Min, grid.a2Max));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int j = 0; j < grid.a2Count; ++j) {
      for (int i = 0; i < grid.a1Count; ++i) {
        // ObstacleHit → 1, SelfIntersecting → 2, Free and NotComputed transparent
        const PostureCell s = slice.cellAt(i, j);
        const double z = s == PostureCell::ObstacleHit ? 1.0
                         : s == PostureCell::SelfIntersecting ? 2.0 : nan;
        data->setCell(i, j, z);
      }
    }
    impl_->map->setDataRange(QCPRange(1.0, 2.0));
    // the slice α0: horizontal in a1–α0, vertical in α0–a2
    PanelItems& below = impl_->panels[kPanelA1Alpha0];
    below.slice->point1->setCoords(0.0, grid.alpha0);
    below.slice->point2->setCoords(1.0, grid.alpha0);
    PanelItems& right = impl_->panels[kPanelAlpha0A2];
    right.slice->point1->setCoords(grid.alpha0, 0.0);
    right.slice->point2->setCoords(grid.alpha0, 1.0);
    impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atTop)->setLabel(
        tr("obstacle map at α₀ = %1 rad").arg(grid.alpha0, 0, 'f', 3));
    impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atTop)->setVisible(true);
    impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atTop)->setTicks(false);
    impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atTop)->setBasePen(Qt::NoPen);
  } else {
    impl_->panels[kPanelA1A2].rect->axis(QCPAxis::atTop)->setVisible(false);
  }
  if (onlyCells)
    impl_->mapLayer->replot();
  else
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PostureSpaceView::setSelectedWaypoint(int k) {
  selected_ = (k >= 0 && k < static_cast<int>(waypoints_.size())) ? k : -1;
  for (int panel = 0; panel < 3; ++panel) {
    PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
    const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
    if (selected_ >= 0) {
      const Posture& w = waypoints_[static_cast<std::size_t>(selected_)];
      items.selected->setData({0.0}, {w[cx]}, {w[cy]}, true);
    } else {
      items.selected->data()->clear();
    }
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

QPointF PostureSpaceView::pixelOf(const Posture& lambda, Panel panel) const {
  const PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
  const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
  return {items.rect->axis(QCPAxis::atBottom)->coordToPixel(lambda[cx]),
          items.rect->axis(QCPAxis::atLeft)->coordToPixel(lambda[cy])};
}

QCPAxisRect* PostureSpaceView::panelRect(Panel panel) const {
  return impl_->panels[static_cast<std::size_t>(panel)].rect;
}

void PostureSpaceView::resetView() {
  // bounds per coordinate over waypoints, path and map
  std::array<double, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  auto include = [&](const Posture& p) {
    for (int c = 0; c < 3; ++c) {
      lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], p[c]);
      hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], p[c]);
    }
  };
  for (const Posture& p : waypoints_) include(p);
  for (const Posture& p : impl_->path) include(p);
  if (impl_->hasMap) {
    include(Posture(impl_->mapSpec.a1Min, impl_->mapSpec.a2Min, impl_->mapSpec.alpha0));
    include(Posture(impl_->mapSpec.a1Max, impl_->mapSpec.a2Max, impl_->mapSpec.alpha0));
  }
  std::array<QCPRange, 3> ranges;
  for (std::size_t c = 0; c < 3; ++c) {
    if (!(lo[c] <= hi[c])) {
      lo[c] = -1.0;
      hi[c] = 1.0;
    }
    const double mid = 0.5 * (lo[c] + hi[c]);
    const double half = 0.5 * std::max(kMinSpan, (hi[c] - lo[c]) * (1.0 + 2.0 * kFitMargin));
    ranges[c] = QCPRange(mid - half, mid + half);
  }
  for (int panel = 0; panel < 3; ++panel) {
    PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
    const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
    items.rect->axis(QCPAxis::atBottom)->setRange(ranges[static_cast<std::size_t>(cx)]);
    items.rect->axis(QCPAxis::atLeft)->setRange(ranges[static_cast<std::size_t>(cy)]);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

// ---------------------------------------------------------------- interaction

int PostureSpaceView::panelAt(const QPointF& pixel) const {
  for (int panel = 0; panel < 3; ++panel)
    if (impl_->panels[static_cast<std::size_t>(panel)].rect->rect().contains(pixel.toPoint())) return panel;
  return -1;
}

int PostureSpaceView::waypointAt(const QPointF& pixel, int panel) const {
  int best = -1;
  double bestDistance = kGrabRadius;
  for (int k = 0; k < static_cast<int>(waypoints_.size()); ++k) {
    const double d = pixelDistance(pixel, pixelOf(waypoints_[static_cast<std::size_t>(k)], Panel(panel)));
    if (d <= bestDistance) {
      bestDistance = d;
      best = k;
    }
  }
  return best;
}

Posture PostureSpaceView::postureAt(const QPointF& pixel, int panel, int* insertIndex) const {
  const PanelItems& items = impl_->panels[static_cast<std::size_t>(panel)];
  const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(panel)];
  const double u = items.rect->axis(QCPAxis::atBottom)->pixelToCoord(pixel.x());
  const double v = items.rect->axis(QCPAxis::atLeft)->pixelToCoord(pixel.y());
  const int third = 3 - cx - cy;
  // the path (or, without one, the waypoint polyline) gives the hidden coordinate and the order
  const std::vector<Posture>& path = impl_->path.size() >= 2 ? impl_->path : waypoints_;
  Posture result = Posture::Zero();
  result[cx] = u;
  result[cy] = v;
  int nearest = -1;
  double nearestDistance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(path.size()); ++i) {
    const double d = pixelDistance(pixel, pixelOf(path[static_cast<std::size_t>(i)], Panel(panel)));
    if (d < nearestDistance) {
      nearestDistance = d;
      nearest = i;
    }
  }
  if (nearest >= 0) result[third] = path[static_cast<std::size_t>(nearest)][third];
  if (insertIndex) {
    // waypoint k sits at the path sample nearest to it; insert after those before `nearest`
    int index = static_cast<int>(waypoints_.size());
    if (nearest >= 0) {
      index = 0;
      for (const Posture& w : waypoints_) {
        int at = 0;
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < static_cast<int>(path.size()); ++i) {
          const double d = (path[static_cast<std::size_t>(i)] - w).squaredNorm();
          if (d < best) {
            best = d;
            at = i;
          }
        }
        if (at <= nearest) ++index;
      }
    }
    *insertIndex = std::clamp(index, 0, static_cast<int>(waypoints_.size()));
  }
  return result;
}

bool PostureSpaceView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != plot_) return QWidget::eventFilter(watched, event);
  Impl& in = *impl_;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      const int panel = panelAt(e->position());
      if (e->button() != Qt::LeftButton || panel < 0) break;
      const int k = waypointAt(e->position(), panel);
      in.pressPixel = e->position();
      in.pressOnEmpty = k < 0;
      if (k < 0) break;  // QCustomPlot pans
      if (k != selected_) {
        setSelectedWaypoint(k);
        emit waypointSelected(k);
      }
      in.dragWaypoint = k;
      in.dragPanel = panel;
      in.dragging = false;
      in.dragBefore = in.dragAfter = waypoints_[static_cast<std::size_t>(k)];
      in.dragId = in.nextDragId++;
      plot_->setFocus();
      return true;
    }
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (in.dragWaypoint < 0) {
        const int panel = panelAt(e->position());
        plot_->setCursor(panel >= 0 && waypointAt(e->position(), panel) >= 0 ? Qt::OpenHandCursor
                                                                              : Qt::ArrowCursor);
        break;
      }
      if (!in.dragging && pixelDistance(e->position(), in.pressPixel) < kDragThreshold) return true;
      in.dragging = true;
      const PanelItems& items = in.panels[static_cast<std::size_t>(in.dragPanel)];
      const auto [cx, cy] = kPanelCoords[static_cast<std::size_t>(in.dragPanel)];
      in.dragAfter = in.dragBefore;
      in.dragAfter[cx] = items.rect->axis(QCPAxis::atBottom)->pixelToCoord(e->position().x());
      in.dragAfter[cy] = items.rect->axis(QCPAxis::atLeft)->pixelToCoord(e->position().y());
      // show the marker under the cursor at once; the app's setWaypoints confirms or corrects it
      std::vector<Posture> shown = waypoints_;
      shown[static_cast<std::size_t>(in.dragWaypoint)] = in.dragAfter;
      const int k = in.dragWaypoint;
      setWaypoints(shown);
      emit waypointDragged(k, in.dragBefore, in.dragAfter, false, in.dragId);
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (in.dragWaypoint >= 0 && e->button() == Qt::LeftButton) {
        if (in.dragging) emit waypointDragged(in.dragWaypoint, in.dragBefore, in.dragAfter, true, in.dragId);
        in.dragWaypoint = -1;
        in.dragging = false;
        return true;
      }
      if (e->button() == Qt::LeftButton && in.pressOnEmpty &&
          pixelDistance(e->position(), in.pressPixel) < kDragThreshold && selected_ >= 0) {
        setSelectedWaypoint(-1);
        emit waypointSelected(-1);
      }
      in.pressOnEmpty = false;
      break;
    }
    case QEvent::MouseButtonDblClick: {
      auto* e = static_cast<QMouseEvent*>(event);
      const int panel = panelAt(e->position());
      if (e->button() != Qt::LeftButton || panel < 0) break;
      if (waypointAt(e->position(), panel) >= 0) return true;
      int index = 0;
      const Posture p = postureAt(e->position(), panel, &index);
      emit waypointInsertRequested(index, p);
      return true;
    }
    case QEvent::KeyPress: {
      auto* e = static_cast<QKeyEvent*>(event);
      if ((e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) && selected_ >= 0) {
        emit waypointRemoveRequested(selected_);
        return true;
      }
      if (e->key() == Qt::Key_F && e->modifiers() == Qt::NoModifier) {
        resetView();
        return true;
      }
      break;
    }
    case QEvent::ContextMenu: {
      auto* e = static_cast<QContextMenuEvent*>(event);
      const int panel = panelAt(e->pos());
      const int k = panel >= 0 ? waypointAt(e->pos(), panel) : -1;
      QMenu menu(this);
      if (k >= 0) {
        if (k != selected_) {
          setSelectedWaypoint(k);
          emit waypointSelected(k);
        }
        QAction* earlier = menu.addAction(tr("Move earlier"));
        earlier->setEnabled(k > 0);
        QAction* later = menu.addAction(tr("Move later"));
        later->setEnabled(k + 1 < static_cast<int>(waypoints_.size()));
        menu.addSeparator();
        QAction* remove = menu.addAction(tr("Delete waypoint"));
        QAction* chosen = menu.exec(e->globalPos());
        if (chosen == earlier) emit waypointMoveRequested(k, k - 1);
        if (chosen == later) emit waypointMoveRequested(k, k + 1);
        if (chosen == remove) emit waypointRemoveRequested(k);
      } else if (panel >= 0) {
        QAction* insert = menu.addAction(tr("Insert waypoint here"));
        QAction* fit = menu.addAction(tr("Fit view"));
        QAction* chosen = menu.exec(e->globalPos());
        if (chosen == insert) {
          int index = 0;
          const Posture p = postureAt(e->pos(), panel, &index);
          emit waypointInsertRequested(index, p);
        }
        if (chosen == fit) resetView();
      }
      return true;
    }
    default:
      break;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace posturelab::widgets
