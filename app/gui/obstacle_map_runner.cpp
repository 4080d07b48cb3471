// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/obstacle_map_runner.hpp"

#include <chrono>

#include "engine/world/world.hpp"

namespace posturelab::gui {

widgets::PostureSliceGrid toViewGrid(const PostureSlice& slice) {
  widgets::PostureSliceGrid grid;
  grid.width = slice.spec.a1Count;
  grid.height = slice.spec.a2Count;
  grid.a1Min = slice.spec.a1Min;
  grid.a1Max = slice.spec.a1Max;
  grid.a2Min = slice.spec.a2Min;
  grid.a2Max = slice.spec.a2Max;
  grid.alpha0 = slice.spec.alpha0;
  grid.cells.resize(slice.cells.size());
  for (std::size_t k = 0; k < slice.cells.size(); ++k) {
    switch (slice.cells[k]) {
      case PostureCell::Free: grid.cells[k] = widgets::PostureCellState::Free; break;
      case PostureCell::ObstacleHit: grid.cells[k] = widgets::PostureCellState::Obstacle; break;
      case PostureCell::SelfIntersecting:
        grid.cells[k] = widgets::PostureCellState::SelfIntersecting;
        break;
      case PostureCell::NotComputed: grid.cells[k] = widgets::PostureCellState::Unknown; break;
    }
  }
  return grid;
}

ObstacleMapRunner::ObstacleMapRunner(QObject* parent) : QObject(parent) {
  pool_.setMaxThreadCount(1);
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMilliseconds);
  connect(&debounce_, &QTimer::timeout, this, &ObstacleMapRunner::start);
}

ObstacleMapRunner::~ObstacleMapRunner() {
  if (cancel_) cancel_->store(true);
  pool_.waitForDone();
}

void ObstacleMapRunner::request(const Scene& scene, double alpha0, double extent) {
  const bool wasBusy = isBusy();
  scene_ = scene;
  alpha0_ = alpha0;
  extent_ = extent;
  debounce_.start();
  if (!wasBusy) emit busyChanged(true);
}

void ObstacleMapRunner::start() {
  if (cancel_) cancel_->store(true);
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const int generation = ++generation_;
  ++pending_;
  PostureSliceSpec spec;
  spec.alpha0 = alpha0_;
  spec.a1Min = spec.a2Min = -extent_;
  spec.a1Max = spec.a2Max = extent_;
  spec.a1Count = spec.a2Count = kGridNodes;
  pool_.start([this, scene = scene_, spec, cancel = cancel_, generation] {
    const auto started = std::chrono::steady_clock::now();
    std::optional<widgets::PostureSliceGrid> grid;
    QString failure;
    if (!cancel->load()) {
      Result<World> world = World::fromScene(scene);
      if (!world) {
        failure = QString::fromStdString(world.error());
      } else {
        const PostureJacobian map(scene.linkLengths());
        PostureSliceOptions options;
        options.cancel = cancel.get();
        options.progress = [this, generation](int done, int total) {
          QMetaObject::invokeMethod(
              this,
              [this, generation, done, total] {
                if (generation == generation_) emit progress(done, total);
              },
              Qt::QueuedConnection);
        };
        Result<PostureSlice> slice = computePostureSlice(*world, map, spec, options);
        if (!slice)
          failure = QString::fromStdString(slice.error());
        else if (!slice->cancelled)
          grid = toViewGrid(*slice);
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    QMetaObject::invokeMethod(
        this,
        [this, generation, grid = std::move(grid), failure, seconds] {
          --pending_;
          if (generation == generation_) {
            if (grid) {
              lastSeconds_ = seconds;
              emit finished(*grid);
            } else if (!failure.isEmpty()) {
              emit failed(failure);
            }
          }
          if (!isBusy()) emit busyChanged(false);
        },
        Qt::QueuedConnection);
  });
}

}  // namespace posturelab::gui
