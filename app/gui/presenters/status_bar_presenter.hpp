// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The status bar: time, real-time factor, frames per second, λ, tip, contact and stability
/// labels of the frame on display, and the one-line messages every part of the workbench
/// reports (kept kMessageMilliseconds). A message wider than the bar's free space first hides
/// the fps, speed, tip, λ and time labels (one by one, until it fits; back when it goes), as
/// do the progress bars of background work when the bar is too narrow for them too; what
/// still does not fit is drawn shortened with its advice kept, is the bar's tooltip and opens
/// whole from a "Details" button beside it (app/gui/message_status_bar.hpp). The runners'
/// progress bars and Cancel are app/gui/runners/background_work_bar.hpp.

#include <QObject>
#include <QPointF>
#include <QString>

#include "posturelab/core/posture.hpp"

class QLabel;
class QToolButton;

namespace posturelab::gui {

class MessageStatusBar;
class PlaybackClock;
class PlaybackPresenter;
struct SimulationResult;

/// Owns the status bar's permanent widgets and writes its messages.
class StatusBarPresenter : public QObject {
  Q_OBJECT
 public:
  /// How long a message stays [ms].
  static constexpr int kMessageMilliseconds = 8000;

  /// Adds the labels to `bar`.
  StatusBarPresenter(MessageStatusBar* bar, const PlaybackClock* clock, const PlaybackPresenter* playback,
                     QObject* parent = nullptr);

 public slots:
  /// A one-line message for kMessageMilliseconds (room made as the file comment says).
  void showMessage(const QString& message);
  /// The labels of the frame at trace row `row` of the run on display (−1: the clock's row).
  void showPlayback(int row);
  /// What a new result says beside its numbers: divergence, the stability warning, notes.
  void showRunMessages(const posturelab::gui::SimulationResult& result);
  /// The scene could not be simulated: the engine's reason.
  void showNotSimulated(const QString& reason);
  /// The world position [m] under the workspace cursor (until the next message).
  void showCursor(QPointF world);
  /// A different scene: empties the message and every label of the old scene's run.
  void clearRun();

 private:
  MessageStatusBar* bar_;
  const PlaybackClock* clock_;
  const PlaybackPresenter* playback_;
  QLabel* time_ = nullptr;
  QLabel* speed_ = nullptr;
  QLabel* fps_ = nullptr;
  QLabel* posture_ = nullptr;
  QLabel* tip_ = nullptr;
  QLabel* contact_ = nullptr;
  QLabel* stability_ = nullptr;
  QToolButton* details_ = nullptr;  ///< "Details": the whole of a shortened message

  /// The width the bar leaves its message [px].
  int messageWidth() const;
  /// Shows the labels a long message hid (time, speed, fps, λ, tip: hidden in the reverse
  /// order while a message needs their room), as many as fit (fitLabels).
  void showAllLabels();
  /// The bar's permanent widgets never ask for more than its width: while they would (the
  /// simulation's and the obstacle map's progress bars up beside all the labels at 1280 px),
  /// the fps, speed, tip, λ and time labels step aside in that order, and come back as the
  /// room does (without a message up; with one, showMessage decides what it needs). Otherwise
  /// the window's minimum width grew past the screen's and the window with it, for good.
  void fitLabels();

 protected:
  /// fitLabels on every layout change and resize of the bar.
  bool eventFilter(QObject* watched, QEvent* event) override;
};

/// "λ = (a1, a2, α0) rad" with three decimals.
QString formatPosture(const Posture& lambda);

}  // namespace posturelab::gui
