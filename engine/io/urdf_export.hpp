// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene's arm as a URDF robot, for `posturelab-cli export --urdf` (ROS, Pinocchio, …).
///
/// Links `base_link` (no inertia, at the world origin) and `link_1` … `link_n`; revolute
/// joints `joint_1` … `joint_n` about z: joint_1 from base_link at the scene's base (x, y, 0),
/// joint_i from link_{i−1} at (L_{i−1}, 0, 0). Each link's inertial: mass m_i, origin at its
/// centre of mass (c_i, 0, 0), inertia ixx = iyy = izz = I_i about it (as in the MJCF export;
/// only izz acts in planar motion), products zero. Joint dynamics: damping b_i (the scene's
/// viscous friction). Limits (required by URDF for revolute joints): ±π rad, effort and
/// velocity kUrdfEffortLimit, kUrdfVelocityLimit (no limit is enforced by PostureLab).
/// Visual and collision: a box along each link, the scene's link width wide. URDF has no
/// gravity and no world geometry: gravity is stated in a comment, obstacles are not exported.
/// Numbers with 17 significant digits.

#include <string>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {

/// Effort limit written on every joint [N·m].
inline constexpr double kUrdfEffortLimit = 1e6;
/// Velocity limit written on every joint [rad/s] (PostureLab's runaway speed).
inline constexpr double kUrdfVelocityLimit = 1e4;

/// The URDF text of the scene's arm (Scene::armModel); fails on an invalid scene.
Result<std::string> sceneToUrdf(const Scene& scene);

}  // namespace posturelab
