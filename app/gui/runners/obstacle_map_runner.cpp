// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/obstacle_map_runner.hpp"

#include <chrono>
#include <memory>
#include <optional>

#include "engine/world/world.hpp"

namespace posturelab::gui {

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
  job_.request([this, scene, spec](const JobContext& context) -> std::function<void()> {
    const auto started = std::chrono::steady_clock::now();
    // Shared so that the delivery (a std::function, copyable) does not copy the grid.
    std::shared_ptr<const PostureSlice> done;
    QString failure;
    if (!context.cancel->load()) {
      Result<World> world = World::fromScene(scene);
      if (!world) {
        failure = QString::fromStdString(world.error());
      } else {
        PostureSliceOptions options;
        options.cancel = context.cancel;
        options.progress = context.progress;
        Result<PostureSlice> slice =
            computePostureSlice(*world, PostureJacobian(scene.linkLengths()), spec, options);
        if (!slice)
          failure = QString::fromStdString(slice.error());
        else if (!slice->cancelled)
          done = std::make_shared<const PostureSlice>(std::move(slice).value());
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return [this, done, failure, seconds, scene] {
      if (done) {
        lastSeconds_ = seconds;
        lastScene_ = scene;
        emit finished(*done);
      } else if (!failure.isEmpty()) {
        emit failed(failure);
      }
    };
  });
}

}  // namespace posturelab::gui
