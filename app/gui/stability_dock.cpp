// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/stability_dock.hpp"

#include <new>

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include "widgets/live_plot.hpp"
#include "widgets/stability_map_plot.hpp"
#include "widgets/view_palette.hpp"
#include "widgets/display_names.hpp"

namespace posturelab::gui {
namespace {

constexpr int kDebounceMilliseconds = 150;
/// How near the cursor must be to the marker to grab it [px].
constexpr double kMarkerGrab = 12.0;

constexpr IntegratorType kIntegrators[] = {IntegratorType::Euler, IntegratorType::SemiImplicitEuler,
                                           IntegratorType::Rk4};

/// The scene's gains when they are the same for every joint.
std::optional<QPointF> uniformGains(const Scene& scene) {
  auto gains = scene.controllerSettings();
  if (!gains || gains->kp.size() == 0) return std::nullopt;
  if (!(gains->kp.array() == gains->kp[0]).all() || !(gains->kv.array() == gains->kv[0]).all()) return std::nullopt;
  return QPointF(gains->kp[0], gains->kv[0]);
}

QCPGraph* markerGraph(QCustomPlot* plot) {
  for (int k = 0; k < plot->graphCount(); ++k)
    if (plot->graph(k)->name() == QCoreApplication::translate("posturelab::widgets::StabilityMapPlot", "scene gains"))
      return plot->graph(k);
  return nullptr;
}

}  // namespace

StabilityDock::StabilityDock(QWidget* parent) : QWidget(parent), job_(kDebounceMilliseconds) {

  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Integrator:")));
  integrator_ = new QComboBox;
  integrator_->setObjectName("stabilityIntegrator");
  integrator_->addItem(tr("the scene's"));
  for (IntegratorType type : kIntegrators) integrator_->addItem(widgets::displayText(displayName(type)));
  top->addWidget(integrator_, 1);
  progress_ = new QProgressBar;
  progress_->setObjectName("stabilityProgress");
  progress_->setRange(0, 1000);
  progress_->setVisible(false);
  top->addWidget(progress_, 1);
  cancelButton_ = new QPushButton(tr("Cancel"));
  cancelButton_->setObjectName("stabilityCancel");
  cancelButton_->setVisible(false);
  top->addWidget(cancelButton_);
  layout->addLayout(top);
  plot_ = new QCustomPlot;
  widgets::stylePlotColours(plot_);
  widgets::followPalette(plot_, [this] {
    widgets::stylePlotColours(plot_);
    plot_->replot(QCustomPlot::rpQueuedReplot);
  });
  plot_->setObjectName("stabilityPlot");
  setAccessibleName(tr("Stability"));
  setAccessibleDescription(tr("The spectral radius of the closed loop over Kp and Kv for one integrator at the "
                              "scene's dt: stable, marginal and unstable gains, the scene's gains and the largest "
                              "stable ones."));
  plot_->setAccessibleName(tr("Stability map"));
  plot_->setAccessibleDescription(tr("Kp across, Kv up, coloured by the spectral radius; drag the circle to set the gains."));
  integrator_->setAccessibleName(tr("Integrator of the stability map"));
  progress_->setAccessibleName(tr("Stability map progress"));

  plot_->setMinimumSize(260, 220);
  plot_->installEventFilter(this);
  layout->addWidget(plot_, 1);
  auto* bottom = new QHBoxLayout;
  suggestionLabel_ = new QLabel;
  suggestionLabel_->setObjectName("stabilitySuggestion");
  suggestionLabel_->setWordWrap(true);
  bottom->addWidget(suggestionLabel_, 1);
  useSuggestion_ = new QPushButton(tr("Use"));
  useSuggestion_->setObjectName("stabilityUseSuggestion");
  useSuggestion_->setAccessibleName(tr("Use the largest stable gains"));
  useSuggestion_->setEnabled(false);
  bottom->addWidget(useSuggestion_);
  layout->addLayout(bottom);
  note_ = new QLabel(tr("Drag the circle to set Kp and Kv (one undoable edit). Rigid plant at the scene's dt, "
                        "gains equal on every joint, linearized at the start of the path."));
  note_->setWordWrap(true);
  note_->setStyleSheet("color: gray;");
  layout->addWidget(note_);

  connect(integrator_, &QComboBox::currentIndexChanged, this, [this] {
    if (scene_) requestMap();
  });
  connect(cancelButton_, &QPushButton::clicked, this, [this] {
    cancel();
    suggestionLabel_->setText(tr("Cancelled."));
  });
  connect(&job_, &DebouncedJob::progress, this,
          [this](int done, int total) { progress_->setValue(static_cast<int>(1000LL * done / std::max(1, total))); });
  connect(useSuggestion_, &QPushButton::clicked, this, [this] {
    if (suggestion_) emit gainsChosen(suggestion_->kp, suggestion_->kv);
  });
}

StabilityDock::~StabilityDock() = default;

void StabilityDock::setScene(const Scene& scene) {
  scene_ = scene;
  gains_ = uniformGains(scene);
  requestMap();
}

void StabilityDock::cancel() {
  job_.cancel();
  wanted_ = false;
  progress_->setVisible(false);
  cancelButton_->setVisible(false);
}

void StabilityDock::requestMap() {
  if (!scene_) return;
  // Axes: a tenth to ten times the scene's gains (their mean for per-joint gains), log-spaced.
  auto gains = scene_->controllerSettings();
  const double kp0 = gains && gains->kp.size() ? std::max(1e-6, gains->kp.mean()) : 1.0;
  const double kv0 = gains && gains->kv.size() ? std::max(1e-6, gains->kv.mean()) : 0.01;
  const int choice = integrator_->currentIndex();
  const IntegratorType integrator = choice <= 0 ? scene_->simulation.integrator : kIntegrators[choice - 1];
  auto kp = axisValues({kp0 / 10.0, kp0 * 10.0, kStabilityDockGrid, true}, "kp");
  auto kv = axisValues({kv0 / 10.0, kv0 * 10.0, kStabilityDockGrid, true}, "kv");
  if (!kp || !kv) return;
  wanted_ = true;
  progress_->setValue(0);
  progress_->setVisible(true);
  cancelButton_->setVisible(true);
  job_.request([this, scene = *scene_, kp = *kp, kv = *kv, integrator](const JobContext& context) -> std::function<void()> {
    const auto compute = [&]() -> Result<std::vector<StabilityMap>> {
      // Out of memory on this worker (a big arm's matrices) is a message, never std::terminate.
      try {
        return computeStabilityMaps(scene, kp, kv, {integrator}, context.control);
      } catch (const std::bad_alloc&) {
        return fail(FailureKind::Memory, "out of memory while computing the stability map");
      }
    };
    auto maps = compute();
    if (context.control.cancelled()) return {};  // the user's Cancel said so already
    if (!maps)
      return [this, message = QString::fromStdString(maps.error())] {
        cancel();
        suggestionLabel_->setText(message);
      };
    return [this, map = std::move(maps->front())] { display(map); };
  });
}

void StabilityDock::display(const StabilityMap& map) {
  wanted_ = false;
  progress_->setVisible(false);
  cancelButton_->setVisible(false);
  map_ = map;
  suggestion_ = map.suggestion;
  widgets::StabilityMapMarks marks;
  marks.sceneGains = gains_;
  marks.suggestion = suggestion_;
  marks.logarithmic = true;
  marks.title = tr("%1, dt = %2 s").arg(widgets::displayText(displayName(map.integrator))).arg(scene_->simulation.dt);
  widgets::showStabilityMap(*plot_, map, marks);
  if (suggestion_)
    suggestionLabel_->setText(tr("Largest stable gains for this dt: Kp %1, Kv %2 (ρ = %3; the edge within %4 "
                                 "in Kp, found by bisection)")
                                  .arg(suggestion_->kp, 0, 'g', 6)
                                  .arg(suggestion_->kv, 0, 'g', 6)
                                  .arg(QString::fromStdString(formatSpectralRadius(suggestion_->rho)))
                                  .arg(suggestion_->kpBracket, 0, 'g', 2));
  else
    suggestionLabel_->setText(tr("No stable gains on this map for this dt."));
  useSuggestion_->setEnabled(suggestion_.has_value());
}

std::optional<QPointF> StabilityDock::markerPixel() const {
  if (!gains_ || !map_ || !plot_->xAxis) return std::nullopt;
  return QPointF(plot_->xAxis->coordToPixel(gains_->x()), plot_->yAxis->coordToPixel(gains_->y()));
}

void StabilityDock::setMarker(double kp, double kv) {
  gains_ = QPointF(kp, kv);
  if (QCPGraph* marker = markerGraph(plot_)) {
    marker->setData({kp}, {kv});
    plot_->replot(QCustomPlot::rpQueuedReplot);
  }
}

bool StabilityDock::eventFilter(QObject* watched, QEvent* event) {
  if (watched != plot_ || !map_) return QWidget::eventFilter(watched, event);
  auto* mouse = dynamic_cast<QMouseEvent*>(event);
  if (mouse == nullptr) return QWidget::eventFilter(watched, event);
  const QPointF at = mouse->position();
  auto gainsAt = [&] {
    const double kp = std::clamp(plot_->xAxis->pixelToCoord(at.x()), map_->kp.front(), map_->kp.back());
    const double kv = std::clamp(plot_->yAxis->pixelToCoord(at.y()), map_->kv.front(), map_->kv.back());
    return QPointF(kp, kv);
  };
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      if (mouse->button() == Qt::LeftButton) {
        const auto marker = markerPixel();
        if (marker && std::hypot(marker->x() - at.x(), marker->y() - at.y()) <= kMarkerGrab) {
          dragging_ = true;
          return true;
        }
      }
      break;
    case QEvent::MouseMove:
      if (dragging_) {
        const QPointF g = gainsAt();
        setMarker(g.x(), g.y());
        return true;
      }
      break;
    case QEvent::MouseButtonRelease:
      if (dragging_ && mouse->button() == Qt::LeftButton) {
        dragging_ = false;
        const QPointF g = gainsAt();
        setMarker(g.x(), g.y());
        emit gainsChosen(g.x(), g.y());
        return true;
      }
      break;
    default:
      break;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace posturelab::gui
