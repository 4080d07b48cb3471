// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the planning tests (engine and GUI): scenes a plan needs the search for.
/// Header-only.

#include <Eigen/Core>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/model/scene.hpp"
#include "support/scene_files.hpp"

namespace posturelab::testing {

/// scenes/paper.json with a disc "blocker" (radius 0.04 m) at the tip of the posture halfway
/// along the straight posture-space route from λ = 0 to the last waypoint: the direct segment
/// is blocked, so a plan needs the search.
inline Scene blockedPaperScene() {
  Scene scene = sceneFile("paper.json");
  const Posture goal = scene.path.waypoints.back();
  const PostureJacobian map(scene.linkLengths());
  Eigen::Matrix2Xd joints;
  jointPositions(scene.linkLengths(), map.jointAngles(0.5 * goal), scene.arm.base, joints);
  Obstacle blocker;
  blocker.shape = CircleObstacle{joints.col(joints.cols() - 1), 0.04};
  blocker.name = "blocker";
  scene.obstacles.push_back(blocker);
  return scene;
}

}  // namespace posturelab::testing
