// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Re-simulates the scene whenever it changes, off the GUI thread. Requests are debounced by
/// a few milliseconds (a drag sends one per mouse move); a new request cancels the run in
/// flight through the engine's cancel flag; the finished runs arrive on the GUI thread by a
/// queued call and are announced with `finished`. With "compare" on, one request runs the
/// scene's own controller first and then the others (feedforward, PD, open loop, computed
/// torque).

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <QObject>
#include <QThreadPool>
#include <QTimer>

#include "engine/model/scene.hpp"
#include "engine/sim/run_memory.hpp"
#include "engine/sim/simulation.hpp"

namespace posturelab::gui {

/// What one request produced.
struct SimulationResult {
  int generation = 0;  ///< the request it answers (increasing)
  Scene scene;         ///< the scene that was run
  /// runs[0] is the scene's own controller; with compare on, the other controllers follow.
  std::vector<SimulationRun> runs;
  /// Non-empty when the scene's own controller could not run at all (invalid scene): the
  /// engine's one-line reason. Failures of compared controllers are in `notes`.
  std::string error;
  /// The error is about memory (over the budget, or the machine ran out): shown in a dialog.
  bool memoryError = false;
  /// One line per problem that did not stop the run (a compared controller that failed, an
  /// obstacle the collision world refused).
  std::vector<std::string> notes;
  double wallSeconds = 0.0;  ///< wall time of the whole request on the worker [s]
};

/// The workbench's memory budget for one request (engine/sim/run_memory.hpp) [bytes].
inline constexpr std::uint64_t kWorkbenchMemoryLimit = kDefaultMemoryLimit;

/// Ok when one run of `scene` fits kWorkbenchMemoryLimit; else the estimate in one line
/// ("needs ≈ 7.1 GB for the trace …"). Scenes are checked with it when they are opened.
Result<std::monostate> checkWorkbenchMemory(const Scene& scene);

/// Debounced, cancellable, off-thread simulation of the current scene.
class SimulationRunner : public QObject {
  Q_OBJECT
 public:
  /// Delay between the last request and the start of the run [ms].
  static constexpr int kDebounceMilliseconds = 4;

  explicit SimulationRunner(QObject* parent = nullptr);
  /// Cancels the run in flight and waits for the worker.
  ~SimulationRunner() override;

  /// Whether the other controllers are run too.
  bool compare() const { return compare_; }
  /// True from a request until its result (or the failure) has been delivered.
  bool isBusy() const { return pending_ > 0 || debounce_.isActive(); }
  /// The last delivered result; null before the first.
  std::shared_ptr<const SimulationResult> lastResult() const { return last_; }

 public slots:
  /// Runs `scene` soon (after the debounce), superseding anything requested before.
  void request(const posturelab::Scene& scene);
  /// Turns compare on or off and re-runs the last requested scene.
  void setCompare(bool on);

 signals:
  /// A request finished (not emitted for superseded requests). On the GUI thread.
  void finished(std::shared_ptr<const posturelab::gui::SimulationResult> result);
  /// Progress of the run in flight: control steps done of total (all controllers together).
  void progress(int done, int total);
  /// isBusy() changed.
  void busyChanged(bool busy);

 private:
  void start();
  void deliver(std::shared_ptr<SimulationResult> result);

  QThreadPool pool_;
  QTimer debounce_;
  Scene requested_;
  bool haveRequest_ = false;
  bool compare_ = false;
  int generation_ = 0;
  int pending_ = 0;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<const SimulationResult> last_;
};

}  // namespace posturelab::gui
