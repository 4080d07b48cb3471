// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene's arm as a MuJoCo model (MJCF XML), for `posturelab-cli export --mjcf`.
///
/// A chain of nested bodies `link_1` … `link_n`: body 1 at the scene's base (x, y, 0), body i
/// at x = L_{i−1} of its parent; each has a hinge `joint_i` about z at its origin (the joint
/// angle is the relative angle q_i, zero along the parent link), damping b_i (the scene's
/// viscous friction), armature 0, and an explicit inertial: mass m_i, centre of mass at
/// (c_i, 0, 0), diaginertia "I_i I_i I_i" (I_i about the centre of mass; only the z moment
/// acts in planar motion, the x and y moments only satisfy MuJoCo's triangle inequality).
/// Gravity is (0, −g, 0), the timestep the scene's dt, integrator "RK4" for rk4 and "Euler"
/// otherwise (MuJoCo's Euler is semi-implicit; the scene's explicit Euler has no MuJoCo
/// equivalent). Each link is drawn and collides as a capsule of the scene's link width
/// (mass from the inertial, not from the geom); links do not collide with each other.
/// Obstacles are static world geoms (contype 0, conaffinity 1): circles as cylinders, boxes as
/// boxes turned about z, polygons as prism meshes of their convex parts; all are as thick (in
/// z) as the links are wide, and named `obstacle_<k>` (1-based; the scene's name in a comment).
/// One motor per joint (`tau_i`, gear 1, unlimited) applies the joint torque.
/// The arm is the controller's model (Scene::armModel); a `plant_model` is not exported.
/// Numbers are written with 17 significant digits, so MuJoCo reads back the scene's values.
/// MuJoCo's XML loader (tinyxml2) refuses elements nested more than 100 deep: the chain's
/// bodies nest one per link inside \<mujoco\>\<worldbody\>, so an arm of more than kMaxMjcfLinks
/// links is refused up front (measured with Debian's MuJoCo: 96 links load, 97 do not).

#include <string>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {

/// Most links an exported chain may have: MuJoCo reads no deeper nesting.
inline constexpr int kMaxMjcfLinks = 96;

/// The MJCF text of the scene; fails on an invalid scene, an arm of more than kMaxMjcfLinks
/// links (saying why) or a polygon that cannot be split.
Result<std::string> sceneToMjcf(const Scene& scene);

}  // namespace posturelab
