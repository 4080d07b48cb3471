// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Re-simulates the scene whenever it changes, off the GUI thread, through the engine's
/// runScene (engine/run/run_scene.hpp, the same pipeline as posturelab-cli run). Requests go
/// through a DebouncedJob: requests within one pass of the event loop coalesce (a drag sends
/// one per mouse move), a new run supersedes the one in flight (app/gui/runners/debounced_job.hpp),
/// and only the newest run is announced with `finished`. With "compare" on, one request runs
/// the scene's own controller and the others (feedforward, PD, open loop, computed torque), in
/// parallel on the available cores. A RunSceneCache kept across requests recomputes only what
/// an edit touches: a gain edit keeps the collision World, an obstacle edit on the rigid plant
/// keeps every controller's motion and redoes only the collision checks
/// (engine/run/run_scene_cache.hpp). cancel() (the user's Cancel) stops the run in flight at its
/// next control step; the result on display stays and `cancelled` says how far the run got.

#include <memory>
#include <string>
#include <vector>

#include <QObject>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/run_memory.hpp"
#include "posturelab/run/run_scene_cache.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world.hpp"
#include "widgets/torque_figure.hpp"

namespace posturelab::gui {

/// What one request produced.
struct SimulationResult {
  int generation = 0;  ///< the request it answers (increasing)
  /// The scene generation it was requested under (SimulationRunner::newScene): delivered only
  /// while that is still the runner's.
  int sceneGeneration = 0;
  Scene scene;         ///< the scene that was run
  /// runs[0] is the scene's own controller; with compare on, the other controllers follow.
  std::vector<SimulationRun> runs;
  /// Per run, the identity of its motion (SceneRuns::motionIds): two results with the same
  /// non-zero ids have the same states, torques and errors, only other contacts.
  std::vector<std::uint64_t> motionIds;
  /// The scene's collision world as the runs used it (null without obstacles); the views ask
  /// it for the contacts at the playback time.
  std::shared_ptr<const World> world;
  /// Non-empty when the scene's own controller could not run at all (invalid scene, or a
  /// collision world that cannot be built): the engine's one-line reason. Failures of
  /// compared controllers are in `notes`.
  std::string error;
  /// The torque plot's data of runs[0], built on the worker (null when runs is empty): the GUI
  /// thread only hands it over (widgets/torque_figure.hpp).
  std::shared_ptr<const widgets::TorqueFigure> torqueFigure;
  /// The error is about memory (over the budget, or the machine ran out): shown in a dialog.
  bool memoryError = false;
  /// One line per problem that did not stop the run (a compared controller that failed).
  std::vector<std::string> notes;
  double wallSeconds = 0.0;  ///< wall time of the whole request on the worker [s]
  /// The run was stopped by its cancel flag before every controller finished: a newer request
  /// superseded it (never announced) or the user cancelled it (announced as `cancelled`).
  bool cancelled = false;
  /// With `cancelled`: how far the scene's own controller got, t = k·dt [s] (0: not started).
  double cancelledAt = 0.0;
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
  /// Delay between the last request and the start of the run [ms] (0: the next pass of the
  /// event loop, which coalesces the requests of one burst).
  static constexpr int kDebounceMilliseconds = 0;

  explicit SimulationRunner(QObject* parent = nullptr);

  /// Whether the other controllers are run too.
  bool compare() const { return compare_; }
  /// True from a request until its result (or the failure) has been delivered.
  bool isBusy() const { return job_.isBusy(); }
  /// The last delivered result; null before the first.
  std::shared_ptr<const SimulationResult> lastResult() const { return last_; }
  /// What the runs reuse from one request to the next; its counters say how much was rebuilt.
  const RunSceneCache& cache() const { return *cache_; }
  /// Runs started so far (superseded ones included).
  int jobsStarted() const { return job_.generation(); }
  /// Runs cancelled by a newer request so far.
  int jobsSuperseded() const { return job_.superseded(); }
  /// Runs cancelled so far (cancel() and newScene() calls that found a run or a request).
  int jobsCancelled() const { return job_.cancelled(); }
  /// The current scene generation (0 until the first newScene()).
  int sceneGeneration() const { return sceneGeneration_; }

 public slots:
  /// Runs `scene` soon (after the debounce), superseding anything requested before.
  void request(const posturelab::Scene& scene);
  /// Turns compare on or off and re-runs the last requested scene.
  void setCompare(bool on);
  /// Stops the run in flight (and drops a request not started): `cancelled` follows, `finished`
  /// does not; the last result stays. A later request runs as usual. False when idle.
  bool cancel();
  /// A different scene (a file opened, or a new one): the runs requested so far belong to the
  /// old one. Their results and cancellations are never delivered (each carries the scene
  /// generation it was requested under, checked on delivery), the run in flight is stopped,
  /// the request not started is dropped and lastResult() is null until the next result.
  void newScene();

 signals:
  /// A request finished (not emitted for superseded requests). On the GUI thread.
  void finished(std::shared_ptr<const posturelab::gui::SimulationResult> result);
  /// A run the user cancelled stopped; `time` is how far the scene's own controller got [s].
  /// On the GUI thread.
  void cancelled(double time);
  /// Progress of the run in flight: control steps done of total (all controllers together).
  void progress(int done, int total);
  /// isBusy() changed.
  void busyChanged(bool busy);

 private:
  /// The whole request on the worker: runScene over the controllers to run.
  static std::shared_ptr<SimulationResult> run(const Scene& scene, bool compare, RunSceneCache* cache,
                                               const JobContext& context, int sceneGeneration);

  Scene requested_;
  bool haveRequest_ = false;
  bool compare_ = false;
  int sceneGeneration_ = 0;
  std::shared_ptr<const SimulationResult> last_;
  /// Before job_: the worker (stopped by job_'s destructor) uses it until then.
  std::unique_ptr<RunSceneCache> cache_ = std::make_unique<RunSceneCache>();
  DebouncedJob job_{kDebounceMilliseconds};
};

}  // namespace posturelab::gui
