// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Collision-free posture paths: a sampling-based search in the posture space (a1, a2, α0)
/// with OMPL, the Box2D world as the validity checker, and the result turned into a scene's
/// waypoints whose *spline* is checked too (paper section 3: the posture space as the place
/// to plan; its Fig. 4 path came from a separate algorithm — this is that algorithm).
///
/// Redundancy: a tip goal is not one posture but the one-parameter family of postures that
/// reach it — α0 over its reachable interval (engine/kinematics/inverse_kinematics.hpp), both branches
/// ±a1, each refined so that the discrete arm's tip is on the target. The goal region samples
/// that family, so the planner picks whichever α0 is easiest to reach without collision.
///
/// Validity of a posture λ: no link touches an obstacle, no two non-adjacent links touch, and
/// every link keeps at least `clearanceMargin` [m] from every obstacle. A straight segment
/// between two postures is valid when every posture on it, checked at a posture-space step of
/// `checkStep` [rad], is valid.
///
/// Output: few waypoints (a deterministic greedy shortcut of the search path: from each kept
/// vertex jump to the farthest one reachable by a valid straight segment), then the C² cubic
/// spline through them is sampled at `checkStep`; wherever it leaves the free space (the
/// spline can cut a corner the straight segments went round), the straight segment it
/// replaces is split at its midpoint, and so on until the spline is free. If that does not
/// settle in `maxRefinements` splits the path is returned with linear interpolation.
///
/// Determinism: with the default planner (RRT-Connect), every random number comes from one
/// std::mt19937_64 seeded with `seed` (the state sampler and the goal sampler are ours), so a
/// plan is reproducible within a process and across processes as long as it finishes before
/// the time limit. Other planners draw from OMPL's own generators, seeded once per process.

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "posturelab/core/run_control.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

struct Scene;

/// OMPL planners offered; names as on the command line.
enum class PlannerAlgorithm {
  RrtConnect,  ///< "rrt-connect" (default): bidirectional, fast, deterministic with a seed
  Rrt,         ///< "rrt"
  RrtStar,     ///< "rrt-star": asymptotically optimal, uses the whole time limit
  Prm,         ///< "prm"
  Kpiece,      ///< "kpiece"
};
std::string_view toString(PlannerAlgorithm algorithm);
std::optional<PlannerAlgorithm> plannerAlgorithmFromString(std::string_view name);

/// The box of the posture space searched [rad].
struct PostureBounds {
  Posture lo{-2.5, -2.5, -3.14159265358979323846};
  Posture hi{2.5, 2.5, 3.14159265358979323846};
};

/// The goal: a posture, or a tip position in world coordinates [m].
using PlanGoal = std::variant<Posture, Eigen::Vector2d>;

/// What to plan.
struct PlanRequest {
  Posture start = Posture::Zero();   ///< start posture (the scene's first waypoint, usually)
  PlanGoal goal = Posture(Posture::Zero());
  PlannerAlgorithm algorithm = PlannerAlgorithm::RrtConnect;
  std::uint64_t seed = 1;
  double timeLimit = 5.0;            ///< [s] of search (wall clock) > 0
  double clearanceMargin = 0.005;    ///< least link–obstacle gap of a valid posture [m] ≥ 0
  double checkStep = 0.01;           ///< posture-space step of segment and spline checks [rad] > 0
  PostureBounds bounds;              ///< widened automatically to contain start and goal
  int goalSamples = 181;             ///< α0 values tried per branch for a tip goal
  int maxRefinements = 64;           ///< segment splits allowed to make the spline free
  /// Cancel: checked by every validity check. Progress: a fraction
  /// (RunControl::reportFraction), called from the planning thread.
  RunControl control;
};

/// A planned path.
struct PlanResult {
  std::vector<Posture> waypoints;    ///< start first, goal last [rad]
  PathInterpolation interpolation = PathInterpolation::CubicSpline;
  Posture goalPosture = Posture::Zero();  ///< the posture chosen at the goal [rad]
  double minClearance = 0.0;         ///< smallest link–obstacle gap along the sampled path [m]
  int searchStates = 0;              ///< vertices of the raw search path
  int refinements = 0;               ///< segment splits made for the spline
  int validGoalPostures = 0;         ///< collision-free postures found in the tip-goal family
  double planSeconds = 0.0;          ///< wall time of the whole call [s]
};

/// Plans from request.start to request.goal among the scene's obstacles with its arm.
/// Fails with a message when the start or the goal is in collision (naming link and
/// obstacle), a tip goal is out of reach or has no collision-free posture, the search finds
/// nothing within the time limit, or it was cancelled.
Result<PlanResult> planPosturePath(const Scene& scene, const PlanRequest& request);

/// Seeds OMPL's process-wide generators (for the planners other than RRT-Connect). Call once,
/// before the first plan, to make those reproducible across processes.
void seedPlannerProcess(std::uint64_t seed);

}  // namespace posturelab
