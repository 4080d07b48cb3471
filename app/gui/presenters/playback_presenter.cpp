// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/presenters/playback_presenter.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include <QDateTime>

#include "app/gui/presenters/playback_clock.hpp"
#include "app/gui/presenters/properties_presenter.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/motor_marks.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/run_figures.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/transport_bar.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {

PlaybackPresenter::PlaybackPresenter(PlaybackClock* clock, const PlaybackViews& views, QObject* parent)
    : QObject(parent), clock_(clock), views_(views) {
  using widgets::TransportBar;
  connect(clock_, &PlaybackClock::timeChanged, this, &PlaybackPresenter::showFrame);
  connect(clock_, &PlaybackClock::playingChanged, views_.transport, &TransportBar::setPlaying);
  connect(clock_, &PlaybackClock::speedChanged, views_.transport, &TransportBar::setSpeed);
  connect(views_.transport, &TransportBar::playPauseRequested, clock_, &PlaybackClock::togglePlay);
  connect(views_.transport, &TransportBar::stepForwardRequested, clock_, [this] { clock_->step(1); });
  connect(views_.transport, &TransportBar::stepBackwardRequested, clock_, [this] { clock_->step(-1); });
  connect(views_.transport, &TransportBar::resetRequested, clock_, &PlaybackClock::reset);
  connect(views_.transport, &TransportBar::scrubbed, clock_, &PlaybackClock::setTime);
  connect(views_.transport, &TransportBar::speedChanged, clock_, &PlaybackClock::setSpeed);
}

PlaybackPresenter::~PlaybackPresenter() = default;

void PlaybackPresenter::startOver() {
  fitPending_ = true;
  clock_->reset();
}

void PlaybackPresenter::clear() {
  frames_.reset();
  result_.reset();
  plotTime_ = std::numeric_limits<double>::quiet_NaN();
  markerRow_ = -1;
  frame_ = widgets::WorkspaceFrame{};
  views_.workspace->setPlaybackFrame(frame_);
  views_.workspace->setBanner(QString());
  views_.postureSpace->setPlaybackMarkersVisible(false);
  views_.torquePlot->clear();
  views_.errorPlot->clear();
  startOver();
}

void PlaybackPresenter::showResult(std::shared_ptr<const SimulationResult> result) {
  if (!result->error.empty() || result->runs.empty()) {
    emit resultRefused(QString::fromStdString(result->error));
    return;
  }
  // Only its trails are read from here on (it refers to the result being replaced).
  const std::unique_ptr<PlaybackFrameBuilder> previous = std::move(frames_);
  // The same motions as on display (an obstacle moved, the arm's runs replayed): the torque
  // and error curves are the same numbers, so the plots keep theirs.
  const bool sameMotions = result_ && !result->motionIds.empty() && result->motionIds == result_->motionIds &&
                           std::find(result->motionIds.begin(), result->motionIds.end(), 0) == result->motionIds.end();
  result_ = std::move(result);
  const Scene& scene = result_->scene;
  const SimulationRun& own = result_->runs.front();
  frames_ = std::make_unique<PlaybackFrameBuilder>(scene, own, result_->world, &curves_,
                                                   sameMotions ? previous.get() : nullptr);

  if (!sameMotions) {
    plotTime_ = std::numeric_limits<double>::quiet_NaN();
    markerRow_ = -1;
    // Built on the worker: what the plot takes is bounded whatever the number of links.
    if (result_->torqueFigure)
      views_.torquePlot->setFigure(result_->torqueFigure);
    else
      widgets::showRunTorques(*views_.torquePlot, own);
    std::vector<const SimulationRun*> runs;
    for (const SimulationRun& run : result_->runs) runs.push_back(&run);
    widgets::showRunErrors(*views_.errorPlot, runs);
  }
  // The motors' limit (the largest joint's) and, for the time-optimal timing, f·limit; the
  // stretches where the run saturated shaded.
  const widgets::TorqueLimitLines lines = widgets::torqueLimitLines(scene);
  views_.torquePlot->setTorqueLimits(lines.limit, lines.feedforwardLimit);
  views_.torquePlot->setSaturatedIntervals(widgets::saturatedIntervals(own.trace));
  views_.workspace->setLinkWidth(scene.arm.effectiveWidth());
  emit resultShown(*result_);

  // A diverged run ends where it diverged: playback stops there, the banner says why (until
  // the next result, i.e. until the scene changes).
  const bool diverged = own.outcome.status == RunStatus::Diverged;
  const double shownDuration = diverged ? std::max(own.dt, own.outcome.time) : scene.timing.duration;
  clock_->setTrace(shownDuration, own.dt);
  views_.transport->setDuration(shownDuration);
  views_.workspace->setBanner(diverged ? tr("%1 %2. %3")
                                             .arg(controllerLabel(own.controller),
                                                  QString::fromStdString(own.outcome.message),
                                                  QString::fromStdString(own.outcome.hint))
                                       : QString());
  showFrame(clock_->time());
  if (fitPending_) {
    fitPending_ = false;
    views_.workspace->fitToScene();
    views_.postureSpace->resetView();
    views_.torquePlot->resetView();
    views_.errorPlot->resetView();
  }
}

void PlaybackPresenter::showFrame(double t) {
  views_.transport->setTime(t);
  if (t != plotTime_) {
    views_.torquePlot->setPlaybackTime(t);
    views_.errorPlot->setPlaybackTime(t);
    plotTime_ = t;
  }
  if (!result_ || !frames_) return;
  const int row = frames_->fillFrame(t, frame_);
  if (row < 0) return;
  views_.workspace->setPlaybackFrame(frame_);
  const Trace& trace = result_->runs.front().trace;

  if (row != markerRow_) {
    const double* values = trace.row(row);
    views_.postureSpace->setPlaybackPostures(Posture(values[kColA1Des], values[kColA2Des], values[kColAlpha0Des]),
                                             Posture(values[kColA1], values[kColA2], values[kColAlpha0]));
    views_.postureSpace->setPlaybackMarkersVisible(true);
    markerRow_ = row;
  }

  ++framesDrawn_;
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  frameTimes_.push_back(now);
  while (!frameTimes_.empty() && frameTimes_.front() < now - 1000) frameTimes_.pop_front();
  emit frameShown(row);
}

double PlaybackPresenter::framesPerSecond() const {
  if (frameTimes_.size() < 2) return 0.0;
  const double span = static_cast<double>(frameTimes_.back() - frameTimes_.front()) / 1000.0;
  return span > 0.0 ? static_cast<double>(frameTimes_.size() - 1) / span : 0.0;
}

}  // namespace posturelab::gui
