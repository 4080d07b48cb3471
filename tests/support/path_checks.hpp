// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the planning tests: independent checks of a posture path against the
/// scene's world, and the tip a posture puts the arm at. Header-only.

#include <QtGlobal>

#include <Eigen/Core>

#include "posturelab/control/posture_path.hpp"
#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab::testing {

/// How many of `samples` postures of `path`, evenly spaced in its parameter over [0, 1]
/// (samples ≥ 2), touch an obstacle of `scene` or the arm itself.
inline int collisionsAlong(const Scene& scene, const PosturePath& path, int samples) {
  const auto world = World::fromScene(scene);
  if (!world) qFatal("%s", world.error().c_str());
  const PostureJacobian map(scene.linkLengths());
  WorldWorkspace ws(*world);
  int collisions = 0;
  for (int s = 0; s < samples; ++s) {
    const WorldSummary summary = world->summarize(map, path.eta(s / double(samples - 1)), ws);
    if (summary.obstacleHit || summary.selfContact) ++collisions;
  }
  return collisions;
}

/// The tip [m] of the scene's arm in posture λ = `lambda`, from the scene's base.
inline Eigen::Vector2d tipOf(const Scene& scene, const Posture& lambda) {
  const PostureJacobian map(scene.linkLengths());
  return tipPosition(scene.linkLengths(), map.jointAngles(lambda), scene.arm.base);
}

}  // namespace posturelab::testing
