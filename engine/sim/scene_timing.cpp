// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/scene_timing.hpp"

#include <utility>

#include "posturelab/control/posture_path.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"

namespace posturelab {

Result<MotorLimits> sceneMotorLimits(const Scene& scene) {
  auto torque = scene.torqueLimits();
  if (!torque) return torque.failure();
  auto speed = scene.speedLimits();
  if (!speed) return speed.failure();
  return MotorLimits{std::move(torque).value(), std::move(speed).value(), scene.timing.torqueFraction};
}

Result<TimeOptimalTiming> retimeScene(const Scene& scene, int grid, std::optional<double> fraction,
                                      RetimeDetail detail) {
  auto limits = sceneMotorLimits(scene);
  if (!limits) return limits.failure();
  if (fraction) limits->torqueFraction = *fraction;
  auto model = scene.armModel();
  if (!model) return model.failure();
  return timeOptimalTiming(*model, PostureJacobian(scene.linkLengths()),
                           PosturePath(scene.path.waypoints, scene.path.interpolation), *limits, grid, detail);
}

Result<TimeScaling> sceneTimeScaling(const Scene& scene) {
  if (scene.timing.profile != TimingProfile::TimeOptimal)
    return TimeScaling(scene.timing.profile, scene.timing.duration, scene.timing.accelFraction);
  auto retimed = retimeScene(scene);
  if (!retimed) return retimed.failure();
  return TimeScaling(retimed->timing);
}

Result<Scene> withResolvedTiming(const Scene& scene) {
  if (scene.timing.profile != TimingProfile::TimeOptimal) return scene;
  auto retimed = retimeScene(scene);
  if (!retimed) return retimed.failure();
  Scene resolved = scene;
  resolved.timing.duration = retimed->duration;
  return resolved;
}

}  // namespace posturelab
