// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The playback clock: plays a finished trace back at real time × speed. A QTimer ticks at
/// about 60 Hz; each tick advances the playback time by the wall time elapsed since the last
/// tick times the speed, so playback stays real-time however long the redraw takes.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace posturelab::gui {

/// Playback time t ∈ [0, duration] with play/pause, step, reset and scrub.
class PlaybackClock : public QObject {
  Q_OBJECT
 public:
  /// Slowest and fastest playback speed (× real time).
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 10.0;
  /// Timer period [ms] (≈ 60 Hz).
  static constexpr int kTickMilliseconds = 16;

  explicit PlaybackClock(QObject* parent = nullptr);

  double time() const { return time_; }          ///< playback time [s]
  double duration() const { return duration_; }  ///< end of the trace [s]
  double speed() const { return speed_; }        ///< × real time
  bool isPlaying() const { return timer_.isActive(); }
  /// Time of one step (arrow keys) [s]: the trace's sample interval.
  double stepSize() const { return step_; }
  /// Ticks delivered during the current or last play, and the wall time they took [s]
  /// (the playback frame rate is ticks / seconds).
  int ticks() const { return ticks_; }
  double playedSeconds() const;

 public slots:
  /// A new trace: its duration [s] and sample interval [s]. Time is clamped into [0, duration].
  void setTrace(double duration, double sampleInterval);
  /// Scrubs to `t` [s], clamped into [0, duration].
  void setTime(double t);
  /// Speed × real time, clamped into [kMinSpeed, kMaxSpeed].
  void setSpeed(double speed);
  void play();
  void pause();
  /// Space: play if paused (from the start when at the end), pause if playing.
  void togglePlay();
  /// Arrow keys: `count` sample intervals forward (count < 0: back); pauses.
  void step(int count);
  /// Home: back to t = 0, paused.
  void reset();
  /// End: to t = duration, paused.
  void toEnd();

 signals:
  /// The playback time changed [s].
  void timeChanged(double t);
  void playingChanged(bool playing);
  void speedChanged(double speed);

 private:
  void tick();
  QTimer timer_;
  QElapsedTimer wall_;
  QElapsedTimer playWall_;
  double time_ = 0.0;
  double duration_ = 0.0;
  double step_ = 0.005;
  double speed_ = 1.0;
  int ticks_ = 0;
};

}  // namespace posturelab::gui
