// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/presenters/playback_clock.hpp"

#include <algorithm>
#include <cmath>

namespace posturelab::gui {

PlaybackClock::PlaybackClock(QObject* parent) : QObject(parent) {
  timer_.setInterval(kTickMilliseconds);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &PlaybackClock::tick);
}

double PlaybackClock::playedSeconds() const {
  return playWall_.isValid() ? static_cast<double>(playWall_.nsecsElapsed()) * 1e-9 : 0.0;
}

void PlaybackClock::setTrace(double duration, double sampleInterval) {
  duration_ = std::isfinite(duration) && duration > 0.0 ? duration : 0.0;
  if (std::isfinite(sampleInterval) && sampleInterval > 0.0) step_ = sampleInterval;
  setTime(time_);
}

void PlaybackClock::setTime(double t) {
  const double clamped = std::isfinite(t) ? std::clamp(t, 0.0, duration_) : 0.0;
  if (clamped == time_) return;
  time_ = clamped;
  emit timeChanged(time_);
}

void PlaybackClock::setSpeed(double speed) {
  const double clamped = std::isfinite(speed) ? std::clamp(speed, kMinSpeed, kMaxSpeed) : 1.0;
  if (clamped == speed_) return;
  speed_ = clamped;
  emit speedChanged(speed_);
}

void PlaybackClock::play() {
  if (isPlaying() || duration_ <= 0.0) return;
  if (time_ >= duration_) setTime(0.0);
  wall_.start();
  playWall_.start();
  ticks_ = 0;
  timer_.start();
  emit playingChanged(true);
}

void PlaybackClock::pause() {
  if (!isPlaying()) return;
  timer_.stop();
  emit playingChanged(false);
}

void PlaybackClock::togglePlay() {
  if (isPlaying())
    pause();
  else
    play();
}

void PlaybackClock::step(int count) {
  pause();
  setTime(time_ + count * step_);
}

void PlaybackClock::reset() {
  pause();
  setTime(0.0);
}

void PlaybackClock::toEnd() {
  pause();
  setTime(duration_);
}

void PlaybackClock::tick() {
  // t ← t + Δt_wall · speed
  const double elapsed = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
  wall_.start();
  ++ticks_;
  const double next = time_ + elapsed * speed_;
  if (next >= duration_) {
    setTime(duration_);
    pause();
    return;
  }
  setTime(next);
}

}  // namespace posturelab::gui
