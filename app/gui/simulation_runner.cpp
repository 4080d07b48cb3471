// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/simulation_runner.hpp"

#include <algorithm>
#include <chrono>
#include <new>
#include <optional>
#include <utility>

#include "engine/world/world.hpp"
#include "engine/world/world_collision_monitor.hpp"

namespace posturelab::gui {

SimulationRunner::SimulationRunner(QObject* parent) : QObject(parent) {
  // One worker: a superseded run stops at its next control step, so the queue stays short.
  pool_.setMaxThreadCount(1);
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMilliseconds);
  connect(&debounce_, &QTimer::timeout, this, &SimulationRunner::start);
}

SimulationRunner::~SimulationRunner() {
  if (cancel_) cancel_->store(true);
  pool_.waitForDone();
}

void SimulationRunner::request(const Scene& scene) {
  const bool wasBusy = isBusy();
  requested_ = scene;
  haveRequest_ = true;
  debounce_.start();
  if (!wasBusy) emit busyChanged(true);
}

void SimulationRunner::setCompare(bool on) {
  if (compare_ == on) return;
  compare_ = on;
  if (haveRequest_) request(requested_);
}

void SimulationRunner::start() {
  if (!haveRequest_) return;
  if (cancel_) cancel_->store(true);
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const int generation = ++generation_;
  ++pending_;
  pool_.start([this, scene = requested_, compare = compare_, cancel = cancel_, generation] {
    auto result = std::make_shared<SimulationResult>();
    result->generation = generation;
    result->scene = scene;
    if (cancel->load()) {
      QMetaObject::invokeMethod(this, [this, result] { deliver(result); }, Qt::QueuedConnection);
      return;
    }
    const auto started = std::chrono::steady_clock::now();

    std::vector<ControllerType> controllers{scene.controller.type};
    if (compare)
      for (ControllerType other : comparedControllers(scene.controller.type))
        controllers.push_back(other);

    // Obstacles mark the trace's collision column; a world that cannot be built only loses that.
    std::optional<World> world;
    if (!scene.obstacles.empty()) {
      Result<World> built = World::fromScene(scene);
      if (built)
        world.emplace(std::move(built).value());
      else
        result->notes.push_back("collision checks off: " + built.error());
    }
    std::vector<std::string> names;
    for (std::size_t k = 0; k < scene.obstacles.size(); ++k) names.push_back(scene.obstacles[k].name);
    const int stepsPerRun = controlSteps(scene);
    const int total = stepsPerRun * static_cast<int>(controllers.size());
    // Every run's trace is kept: the budget is shared by the runs of this request.
    const std::uint64_t perRun = estimateRunMemory(scene).total();
    std::uint64_t budget = kWorkbenchMemoryLimit;

    try {
      for (std::size_t c = 0; c < controllers.size(); ++c) {
        if (cancel->load()) break;
        if (c > 0 && perRun > budget) {
          result->notes.push_back("compare: " + std::string(toString(controllers[c])) +
                                  " and later controllers not run: each run needs ≈ " + formatBytes(perRun) +
                                  ", more than is left of the " + formatBinaryBytes(kWorkbenchMemoryLimit) + " budget");
          break;
        }
        std::optional<WorldCollisionMonitor> monitor;
        if (world) monitor.emplace(*world, names);
        SimulationOptions options;
        options.memoryLimit = budget;
        options.cancel = cancel.get();
        options.collisions = monitor ? &*monitor : nullptr;
        const int offset = static_cast<int>(c) * stepsPerRun;
        options.progress = [this, offset, total, generation](int step, int) {
          QMetaObject::invokeMethod(
              this,
              [this, done = offset + step, total, generation] {
                if (generation == generation_) emit progress(done, total);
              },
              Qt::QueuedConnection);
        };
        Result<SimulationRun> run = simulate(scene, controllers[c], options);
        if (!run) {
          if (c == 0) {
            result->error = run.error();
            result->memoryError = perRun > budget;
            break;
          }
          result->notes.push_back(std::string(toString(controllers[c])) + ": " + run.error());
          continue;
        }
        result->runs.push_back(std::move(run).value());
        budget -= std::min(budget, perRun);
      }
    } catch (const std::bad_alloc&) {
      // The estimate is generous, but the machine may have less than the budget free.
      result->runs.clear();
      result->error = "out of memory while simulating (the run needs ≈ " + formatBytes(perRun) +
                      "): use a larger dt, a shorter duration or fewer links";
      result->memoryError = true;
    }
    result->wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    QMetaObject::invokeMethod(this, [this, result] { deliver(result); }, Qt::QueuedConnection);
  });
}

Result<std::monostate> checkWorkbenchMemory(const Scene& scene) {
  return checkRunMemory(estimateRunMemory(scene), kWorkbenchMemoryLimit,
                        "the limit (posturelab-cli run --memory-limit runs it headless)");
}

void SimulationRunner::deliver(std::shared_ptr<SimulationResult> result) {
  --pending_;
  // The newest run started is shown even while a newer request waits out its debounce: a
  // drag then shows the run of the previous mouse position instead of nothing.
  const bool current = result->generation == generation_;
  if (current) {
    last_ = result;
    emit finished(last_);
  }
  if (!isBusy()) emit busyChanged(false);
}

}  // namespace posturelab::gui
