// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A run's collision record redone for other obstacles, without simulating again.
///
/// On the rigid plant the obstacles are only watched: the CollisionMonitor is asked once per
/// trace row whether the arm at that row's q overlaps something, and nothing it answers feeds
/// back into the motion (runScene never stops at a collision). So when only the obstacles of a
/// scene change, every state, torque and error of a run stays the same number, and what
/// simulate() would give is the old trace with its collision, contact_force and contact_links
/// columns, the contact log and the outcome recomputed from the trace's own q — exactly the
/// per-row rule of engine/sim/simulation.cpp (the first collision names the step, the time,
/// the link and the obstacle). A drag of an obstacle then costs the collision queries alone.

#include <functional>
#include <optional>

#include <Eigen/Core>

#include "posturelab/core/run_control.hpp"
#include "posturelab/plant/collision_monitor.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {

/// True when `run`'s motion does not depend on the obstacles: driven on the rigid plant, one
/// controller evaluation per row, and ended at t = T (status ok or collision), so every row is there.
bool motionIgnoresObstacles(const SimulationRun& run);

/// `run` as simulate() would have produced it with `monitor` watching instead (null: no
/// obstacles): the same trace with the contact columns, contacts and outcome recomputed row
/// by row from the trace's q. Precondition: motionIgnoresObstacles(run). Checks
/// `control`'s cancel every few rows and returns nothing when it is set; reports progress
/// once, at the end, with (steps, steps).
/// `linkLengths` [m] and `base` [m] are the run's arm (the arm's pose per row is recomputed
/// from q as simulate() computes it, engine/sim/arm_pose.hpp).
/// `rowJoints` (optional): every row's joint positions as rowJointPositions() gives them for
/// this run and arm; then no forward kinematics is done here (the numbers are the same bits).
std::optional<SimulationRun> replayCollisions(const SimulationRun& run, const Eigen::VectorXd& linkLengths,
                                              const Eigen::Vector2d& base, CollisionMonitor* monitor,
                                              const RunControl& control = {},
                                              const Eigen::Matrix2Xd* rowJoints = nullptr);

/// The joint positions p_0 … p_n relative to the base [m] of every row of `trace` (from its q),
/// as computeArmPose gives them (engine/sim/arm_pose.hpp): 2 × rows·(n+1), row k in columns
/// k·(n+1) … k·(n+1) + n. What a kept motion stores so that each replay skips the trigonometry.
Eigen::Matrix2Xd rowJointPositions(const Trace& trace, const Eigen::VectorXd& linkLengths, const Eigen::Vector2d& base);

}  // namespace posturelab
