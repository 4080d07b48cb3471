// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The status bar's sign of life for the background runners: for the simulation and for the
/// obstacle map a label, a progress bar and a Cancel button, shown while that runner reports
/// progress (only work that lasts does: DebouncedJob::kProgressDelayMilliseconds) and hidden
/// when it is idle again. One Cancel action cancels both, and so does Esc while some bar is
/// shown — Esc as the last resort: a key press that no widget or tool took (the tip-path and
/// plan tools end with Esc, the workspace drops its selection with it) reaches the window,
/// where this catches it. A cancelled run leaves the result on display and says how far it
/// got ("Simulation cancelled at t = 1.234 s").

#include <QObject>
#include <QString>

class QAction;
class QLabel;
class QProgressBar;
class QStatusBar;
class QToolButton;
class QWidget;

namespace posturelab::gui {

class ObstacleMapRunner;
class SimulationRunner;

/// Progress bars and Cancel for the workbench's runners.
class BackgroundWorkBar : public QObject {
  Q_OBJECT
 public:
  /// Adds the two progress groups to `bar` and watches `window` for an Esc nothing else took.
  BackgroundWorkBar(QStatusBar* bar, QWidget* window, SimulationRunner* simulation, ObstacleMapRunner* map,
                    QObject* parent = nullptr);

  /// "Cancel background work" (shown with Esc): cancels the simulation and the map in flight;
  /// enabled while some progress bar is shown.
  QAction* cancelAction() const { return cancelAction_; }

 public slots:
  /// Cancels whatever runs (the Cancel action, Esc and both buttons do this).
  void cancelAll();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  /// One line for the status bar ("Simulation cancelled at t = … s").
  void message(const QString& text);

 private:
  /// One runner's label, bar and button in the status bar.
  struct Group {
    QWidget* box = nullptr;
    QLabel* label = nullptr;
    QProgressBar* bar = nullptr;
    QToolButton* cancel = nullptr;
  };
  Group addGroup(QStatusBar* bar, const QString& name, const QString& label);
  void showProgress(Group& group, int done, int total);
  void hide(Group& group);
  void updateCancelAction();

  SimulationRunner* simulation_;
  ObstacleMapRunner* map_;
  Group simulationGroup_;
  Group mapGroup_;
  QAction* cancelAction_ = nullptr;
};

}  // namespace posturelab::gui
