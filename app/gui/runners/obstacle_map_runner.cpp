// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/obstacle_map_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>

#include "posturelab/world/world.hpp"

namespace posturelab::gui {
namespace {

bool sameSpec(const PostureSliceSpec& a, const PostureSliceSpec& b) {
  return a.alpha0 == b.alpha0 && a.a1Min == b.a1Min && a.a1Max == b.a1Max && a.a2Min == b.a2Min &&
         a.a2Max == b.a2Max && a.a1Count == b.a1Count && a.a2Count == b.a2Count;
}

/// What the map is computed from besides the slice: the arm and the obstacles.
Scene mapInputs(const Scene& scene) {
  Scene inputs;
  inputs.arm = scene.arm;
  inputs.obstacles = scene.obstacles;
  return inputs;
}

}  // namespace

int ObstacleMapRunner::coarseNodes(int links) {
  if (links <= kCoarseFullLinks) return kCoarseNodes;
  // The same work as kCoarseNodes² nodes at kCoarseFullLinks links: nodes² · n = const.
  const double nodes = kCoarseNodes * std::sqrt(static_cast<double>(kCoarseFullLinks) / links);
  return std::max(kCoarseMinNodes, static_cast<int>(std::lround(nodes)));
}

ObstacleMapRunner::ObstacleMapRunner(QObject* parent) : QObject(parent) {
  connect(&job_, &DebouncedJob::progress, this, &ObstacleMapRunner::progress);
  connect(&job_, &DebouncedJob::busyChanged, this, &ObstacleMapRunner::busyChanged);
}

void ObstacleMapRunner::request(const Scene& scene, double alpha0, double extent) {
  PostureSliceSpec spec;
  spec.alpha0 = alpha0;
  spec.a1Min = spec.a2Min = -extent;
  spec.a1Max = spec.a2Max = extent;
  spec.a1Count = spec.a2Count = kGridNodes;
  Scene inputs = mapInputs(scene);
  if (requested_ && requested_->first == inputs && sameSpec(requested_->second, spec)) return;
  requested_.emplace(std::move(inputs), spec);
  const int request = ++*requests_;
  job_.request([this, scene, spec, request, requests = requests_](const JobContext& context) -> std::function<void()> {
    const auto started = std::chrono::steady_clock::now();
    QString failure;
    // A stopped job delivers nothing: the user's cancel() said so already (and a superseded
    // job's delivery is dropped).
    const std::function<void()> stopped;
    if (context.control.cancelled()) return stopped;
    Result<World> world = World::fromScene(scene);
    if (!world) {
      failure = QString::fromStdString(world.error());
      return [this, failure] { emit failed(failure); };
    }
    const PostureJacobian map(scene.linkLengths());
    PostureSliceOptions options;
    options.control = context.control;
    // The coarse grid first, delivered at once.
    PostureSliceSpec coarseSpec = spec;
    coarseSpec.a1Count = coarseSpec.a2Count = coarseNodes(scene.links());
    Result<PostureSlice> coarse = computePostureSlice(*world, map, coarseSpec, options);
    if (!coarse) {
      failure = QString::fromStdString(coarse.error());
      return [this, failure] { emit failed(failure); };
    }
    if (coarse->cancelled) return stopped;
    // Shared so that the delivery (a std::function, copyable) does not copy the grid.
    auto coarseDone = std::make_shared<const PostureSlice>(std::move(coarse).value());
    context.deliverPartial([this, coarseDone, scene] {
      lastScene_ = scene;
      emit finished(*coarseDone);
    });
    // The full grid once the edits pause: during a drag the next request cancels this wait,
    // so the cores go to the next coarse map and simulation instead of a map soon stale. A
    // newer request that waits for this job (it superseded another) ends it here too.
    const auto refineAt = std::chrono::steady_clock::now() + std::chrono::milliseconds(kRefineDelayMilliseconds);
    while (std::chrono::steady_clock::now() < refineAt) {
      if (context.control.cancelled() || requests->load() != request) return stopped;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    Result<PostureSlice> slice = computePostureSlice(*world, map, spec, options);
    if (!slice) {
      failure = QString::fromStdString(slice.error());
      return [this, failure] { emit failed(failure); };
    }
    if (slice->cancelled) return stopped;
    auto done = std::make_shared<const PostureSlice>(std::move(slice).value());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return [this, done, seconds, scene] {
      lastSeconds_ = seconds;
      lastScene_ = scene;
      emit finished(*done);
    };
  });
}

bool ObstacleMapRunner::cancel() {
  const DebouncedJob::Cancelled what = job_.cancel();
  if (what == DebouncedJob::Cancelled::Nothing) return false;
  // The map on display is not of the newest request's inputs: the next request computes.
  requested_.reset();
  // Said at once, also for a map still stopping: a request that follows (a new edit, a refit)
  // replaces the stopping job, whose own delivery would then never come.
  emit cancelled();
  return true;
}

}  // namespace posturelab::gui
