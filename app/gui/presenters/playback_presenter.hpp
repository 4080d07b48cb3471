// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Plays the simulation result on display back: takes each finished result of the simulation
/// runner (plots, tip trails, the clock's trace), and at every playback time t draws the
/// workspace frame of PlaybackFrameBuilder (the one frame builder), the plots' cursors and the
/// playback markers in the posture space; the transport bar drives the clock. Counts the
/// frames drawn for the status bar.

#include <deque>
#include <limits>
#include <memory>

#include <QObject>
#include <QString>
#include <QtGlobal>

#include "app/gui/presenters/playback_frame.hpp"
#include "app/gui/runners/simulation_runner.hpp"

namespace posturelab::widgets {
class ErrorPlot;
class PostureSpaceView;
class TorquePlot;
class TransportBar;
class WorkspaceView;
}  // namespace posturelab::widgets

namespace posturelab::gui {

class PlaybackClock;

/// The views a playback draws into.
struct PlaybackViews {
  widgets::WorkspaceView* workspace = nullptr;
  widgets::PostureSpaceView* postureSpace = nullptr;
  widgets::TorquePlot* torquePlot = nullptr;
  widgets::ErrorPlot* errorPlot = nullptr;
  widgets::TransportBar* transport = nullptr;
};

/// Result on display → views, clock ↔ transport bar.
class PlaybackPresenter : public QObject {
  Q_OBJECT
 public:
  PlaybackPresenter(PlaybackClock* clock, const PlaybackViews& views, QObject* parent = nullptr);
  ~PlaybackPresenter() override;

  /// The simulation result on display (null before the first valid one).
  std::shared_ptr<const SimulationResult> result() const { return result_; }
  /// Frames drawn so far, and the rate over the last second [frames/s].
  long framesDrawn() const { return framesDrawn_; }
  double framesPerSecond() const;

 public slots:
  /// A finished request of the simulation runner: a valid one goes on display (resultShown,
  /// then the frame at the clock's time); one whose own controller could not run keeps the
  /// previous result on display (resultRefused).
  void showResult(std::shared_ptr<const posturelab::gui::SimulationResult> result);
  /// Draws the frame at playback time t [s].
  void showFrame(double t);
  /// A new scene: the next result fits the views to it, and playback starts at t = 0.
  void startOver();
  /// A different scene (a file opened): drops the result on display and empties what showed
  /// it (arm, trails, contacts, banner, plots, posture markers), then startOver().
  void clear();

 signals:
  /// A valid result is now on display (before its first frame is drawn).
  void resultShown(const posturelab::gui::SimulationResult& result);
  /// A result could not be shown: the engine's reason.
  void resultRefused(const QString& reason);
  /// A frame was drawn at trace row `row` of the run on display.
  void frameShown(int row);

 private:
  PlaybackClock* clock_;
  PlaybackViews views_;
  std::shared_ptr<const SimulationResult> result_;
  /// The frame builder of result_'s own run (reads result_, which it must not outlive).
  std::unique_ptr<PlaybackFrameBuilder> frames_;
  SerpenoidCurveCache curves_;  ///< the curve drawn last (frames_ reuses it)
  /// The playback parts of the frame on display (filled in place each frame).
  widgets::WorkspaceFrame frame_;
  bool fitPending_ = true;
  long framesDrawn_ = 0;
  /// What the plots' cursors and the posture markers last showed: while a drag replays the
  /// same motions, an unchanged time and row need no replot (NaN / −1: nothing yet).
  double plotTime_ = std::numeric_limits<double>::quiet_NaN();
  int markerRow_ = -1;
  std::deque<qint64> frameTimes_;  ///< ms timestamps of the frames of the last second
};

}  // namespace posturelab::gui
