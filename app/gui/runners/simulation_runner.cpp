// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/simulation_runner.hpp"

#include <chrono>
#include <utility>

#include "posturelab/run/run_scene.hpp"

namespace posturelab::gui {

SimulationRunner::SimulationRunner(QObject* parent) : QObject(parent) {
  connect(&job_, &DebouncedJob::progress, this, &SimulationRunner::progress);
  connect(&job_, &DebouncedJob::busyChanged, this, &SimulationRunner::busyChanged);
}

void SimulationRunner::request(const Scene& scene) {
  requested_ = scene;
  haveRequest_ = true;
  job_.request([this, scene, compare = compare_, cache = cache_.get(),
                sceneGeneration = sceneGeneration_](const JobContext& context) -> std::function<void()> {
    std::shared_ptr<SimulationResult> result = run(scene, compare, cache, context, sceneGeneration);
    return [this, result] {
      // A run of a scene that was replaced since is of no use, whatever it found.
      if (result->sceneGeneration != sceneGeneration_) return;
      // Delivered while cancelled only when the user cancelled (a superseded run is dropped).
      if (result->cancelled) {
        emit cancelled(result->cancelledAt);
        return;
      }
      last_ = result;
      emit finished(last_);
    };
  });
}

bool SimulationRunner::cancel() {
  const DebouncedJob::Cancelled what = job_.cancel();
  // A request that never started has no result to report it: say so here.
  if (what == DebouncedJob::Cancelled::Request) emit cancelled(0.0);
  return what != DebouncedJob::Cancelled::Nothing;
}

void SimulationRunner::newScene() {
  ++sceneGeneration_;
  job_.cancel();
  last_.reset();
  haveRequest_ = false;
}

void SimulationRunner::setCompare(bool on) {
  if (compare_ == on) return;
  compare_ = on;
  if (haveRequest_) request(requested_);
}

std::shared_ptr<SimulationResult> SimulationRunner::run(const Scene& scene, bool compare, RunSceneCache* cache,
                                                        const JobContext& context, int sceneGeneration) {
  auto result = std::make_shared<SimulationResult>();
  result->generation = context.generation;
  result->sceneGeneration = sceneGeneration;
  result->scene = scene;
  if (context.control.cancelled()) return result;
  const auto started = std::chrono::steady_clock::now();

  std::vector<ControllerType> controllers{scene.controller.type};
  if (compare)
    for (ControllerType other : comparedControllers(scene.controller.type)) controllers.push_back(other);
  RunSceneOptions options;
  options.control = context.control;
  options.memoryLimit = kWorkbenchMemoryLimit;
  options.cache = cache;
  Result<SceneRuns> runs = runScene(scene, controllers, options);
  if (!runs) {
    result->error = runs.error();
  } else {
    result->world = std::move(runs->world);
    result->runs = std::move(runs->runs);
    result->motionIds = std::move(runs->motionIds);
    for (const ControllerFailure& failure : runs->failures) {
      if (failure.controller == scene.controller.type) {
        result->error = failure.reason;
        result->memoryError = failure.kind == FailureKind::Memory;
        result->runs.clear();
        result->motionIds.clear();
        break;
      }
      result->notes.push_back(std::string(toString(failure.controller)) + ": " + failure.reason);
    }
  }
  // Cancelled when some controller did not finish; a flag raised after the last step changes nothing.
  if (context.control.cancelled()) {
    std::size_t stopped = 0;
    for (const SimulationRun& run : result->runs)
      if (run.outcome.status == RunStatus::Cancelled) ++stopped;
    const std::size_t accounted = result->runs.size() + (runs ? runs->failures.size() : 0);
    result->cancelled = runs && result->error.empty() && (stopped > 0 || accounted < controllers.size());
    if (result->cancelled && !result->runs.empty() && result->runs.front().controller == scene.controller.type) {
      const RunOutcome& own = result->runs.front().outcome;
      result->cancelledAt = own.status == RunStatus::Cancelled ? own.time : scene.timing.duration;
    }
  }
  // The plot data of the run on display, here rather than on the GUI thread: O(n·K) for n
  // joints and K rows (a copy of the run shares its trace's rows).
  if (!result->cancelled && !result->runs.empty())
    result->torqueFigure = widgets::buildTorqueFigure(std::make_shared<const SimulationRun>(result->runs.front()));
  result->wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

Result<std::monostate> checkWorkbenchMemory(const Scene& scene) {
  return checkRunMemory(estimateRunMemory(scene), kWorkbenchMemoryLimit,
                        "the limit (posturelab-cli run --memory-limit runs it headless)");
}

}  // namespace posturelab::gui
