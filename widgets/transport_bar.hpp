// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Playback controls: play/pause, step, reset, a scrubbing timeline, speed and "t / T".
/// The bar owns no clock: it emits requests and shows what the app tells it.

#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace posturelab::widgets {

/// A horizontal transport bar. Keyboard shortcuts (while its window is active and no text
/// field takes the key): Space play/pause, Left/Right step, Home reset, End jump to the end.
/// A click on the timeline's groove seeks there; the timeline and the speed box take focus. The actions are public
/// so the app can also put them in a menu.
class TransportBar : public QWidget {
  Q_OBJECT
 public:
  explicit TransportBar(QWidget* parent = nullptr);

  /// Motion duration T [s] ≥ 0: the slider spans [0, T].
  void setDuration(double duration);
  /// The playback time t [s], shown in the label and on the slider (no signal).
  void setTime(double t);
  /// Whether the app is playing (button icon and text; no signal).
  void setPlaying(bool playing);
  /// Speed factor shown in the selector, snapped to the nearest entry (no signal).
  void setSpeed(double factor);

  double duration() const { return duration_; }
  double time() const { return time_; }
  bool isPlaying() const { return playing_; }
  double speed() const;

  QAction* playPauseAction() const { return playAction_; }
  QAction* stepBackwardAction() const { return stepBackAction_; }
  QAction* stepForwardAction() const { return stepForwardAction_; }
  QAction* resetAction() const { return resetAction_; }
  QAction* endAction() const { return endAction_; }
  QSlider* timelineSlider() const { return slider_; }
  QComboBox* speedSelector() const { return speedBox_; }
  /// Time label text, "t / T" e.g. "1.235 / 8.000 s".
  QString timeText() const;

  /// Slider resolution: steps per second of trace.
  static constexpr int kSliderStepsPerSecond = 1000;
  /// Speed factors offered (×).
  static constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0};

 signals:
  /// Play/pause pressed (button or Space); the app toggles its clock and calls setPlaying.
  void playPauseRequested();
  /// One step back / forward (Left / Right arrow or buttons).
  void stepBackwardRequested();
  void stepForwardRequested();
  /// Back to t = 0 (Home or button).
  void resetRequested();
  /// The user dragged or clicked the timeline to time t [s], or pressed End (t = T).
  void scrubbed(double t);
  /// The user picked a speed factor (0.1 … 10).
  void speedChanged(double factor);

 private:
  /// Transport icons in the palette's button text colour.
  void updateIcons();
  void updateLabel();
  double duration_ = 0.0;
  double time_ = 0.0;
  bool playing_ = false;
  QAction* playAction_ = nullptr;
  QAction* stepBackAction_ = nullptr;
  QAction* stepForwardAction_ = nullptr;
  QAction* resetAction_ = nullptr;
  QAction* endAction_ = nullptr;
  QToolButton* playButton_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speedBox_ = nullptr;
  QLabel* timeLabel_ = nullptr;
};

}  // namespace posturelab::widgets
