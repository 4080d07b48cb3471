// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Workspace path tracking through the arm's redundancy: a tip polyline in, a posture path out
/// (paper, conclusion: the posture-space feedforward controller "made the hyper-redundant
/// manipulator track the work space path accurately" — this builds the posture path it tracks).
///
/// The redundancy of one tip position p (relative to the base, d = |p|): with A = J0⁻¹(d/ℓ)
/// and the direction β = atan2(p_y, p_x), the closed form (5) puts (a1, a2) on the circle
/// a1² + a2² = A²; with its angle φ, a1 = A·sin φ, a2 = A·cos φ, α0 = β − A·cos φ. φ ∈ (0, π) is
/// the branch +a1, φ ∈ (π, 2π) the branch −a1, and the two branches meet smoothly at the ends
/// of the α0 interval β ± A (φ = 0, π), where a1 = 0. So the family of postures reaching p is
/// one closed curve, and each of its points is refined by the tip-exact IK (α0 held) so that
/// the discrete arm's tip is on p.
///
/// Method:
/// 1. Stations: the given points and points in between along each segment, at most
///    `stationSpacing` apart in the workspace, closer where β or A change fast (near the base,
///    near full reach), so that neighbouring stations' families are close.
/// 2. Candidates: at every station, 2·samples angles φ_k = 2π(k + ½)/(2·samples), each made
///    tip-exact; a candidate is free when no link touches an obstacle or a non-adjacent link
///    and every gap (obstacle and self, engine/world/self_clearance.hpp) is ≥ `clearance`.
/// 3. Choice (dynamic programming over stations × candidates): first the widest path, the
///    largest achievable smallest gap B over the stations, on one branch (either) and across
///    branches; then, among candidates whose gap is ≥ max(clearance, 0.95·B), the path that
///    minimizes, lexicographically, (branch changes, Σ ℓ·‖Δλ‖²/h + Σ (h/ℓ)·(w/gap)) — h the
///    workspace step between stations [m], w the link width. So α0 changes smoothly, the arm
///    keeps its largest room, and the branch changes only when no single-branch path is free;
///    every change is reported. Neighbouring stations may only be joined when ‖Δλ‖ is small
///    (no jumps).
/// 4. Waypoints: the chosen postures of the given points are the first knots of the scene's
///    C² cubic spline (engine/control/posture_path.hpp); the spline is then sampled densely
///    (tip steps ≤ 0.25 mm) and every knot span whose tip strays more than `deviationBound` from
///    its polyline segment, or whose arm comes closer than `clearance` to an obstacle or itself,
///    gets the chosen station in its middle as a new knot (or, between adjacent stations, a
///    new station halfway); repeated until every span passes. The given points stay knots, so
///    the desired tip passes through each of them to the tip-exact IK's 1e-12·ℓ.
///
/// Refusals (Result failure, one line, 1-based indices): fewer than two points, a point that is
/// not finite, coincides with the next one, lies beyond the reach or inside an obstacle, a
/// point or a place on a segment where no posture keeps the clearance, a segment whose free
/// postures cannot be joined without a jump, a span that cannot be made to pass; cancelled.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "posturelab/core/run_control.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/kinematics/inverse_kinematics.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

struct Scene;

/// What to track.
struct TipPathRequest {
  std::vector<Eigen::Vector2d> points;  ///< tip positions in world coordinates [m], ≥ 2, in order
  double clearance = 0.005;             ///< least gap of every link to obstacles and to itself [m] ≥ 0
  int samples = 64;                     ///< α0 values per branch at every station, in [4, 4096]
  double deviationBound = 0.002;        ///< largest tip distance from the polyline [m] > 0
  double stationSpacing = 0.005;        ///< largest workspace step between stations [m] > 0
  /// Cancel: checked at every station. Progress: a fraction (RunControl::reportFraction),
  /// called from the calling thread.
  RunControl control;
};

/// Where the chosen postures change from one branch (sign of a1) to the other.
struct BranchChange {
  int segment = 0;                                ///< 0-based: between points segment and segment + 1
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();  ///< tip position there (world) [m]
};

/// The posture path that tracks the tip polyline.
struct TipPathResult {
  std::vector<Posture> waypoints;      ///< the scene's new path.waypoints [rad]
  PathInterpolation interpolation = PathInterpolation::CubicSpline;
  std::vector<int> pointWaypoints;     ///< for each given point, the index of its waypoint
  double minClearance = 0.0;           ///< least gap to obstacles or itself along the spline [m]
  double maxPolylineDeviation = 0.0;   ///< largest tip distance from its segment along the spline [m]
  double maxPointError = 0.0;          ///< largest |desired tip − point| at the points' knots [m]
  Alpha0Range alpha0Range;             ///< smallest and largest α0 along the spline [rad]
  std::vector<BranchChange> branchChanges;  ///< empty when the whole path is on one branch
  double bottleneckClearance = 0.0;    ///< B of the widest path over the stations [m]
  int stations = 0;                    ///< stations of the dynamic programme
  int insertedWaypoints = 0;           ///< knots added between the given points
  double planSeconds = 0.0;            ///< wall time of the whole call [s]
};

/// Tracks `request.points` with the scene's arm among its obstacles; see @file.
Result<TipPathResult> trackTipPath(const Scene& scene, const TipPathRequest& request);

}  // namespace posturelab
