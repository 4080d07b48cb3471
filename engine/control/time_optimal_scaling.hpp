// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The fastest time scaling of a posture path within the motors' limits, from rest to rest
/// (time-optimal path parameterization: Bobrow 1985; on a grid as in Pham's TOPP-RA, 2018).
///
/// Along the path q(s) = Jλ·η(s), s ∈ [0, 1], with q̇ = q′·ṡ and q̈ = q′·s̈ + q″·ṡ², the
/// torque of paper (13)–(14) (no joint friction) is, per joint i,
///   τ_i = a_i(s)·s̈ + b_i(s)·ṡ² + c_i(s),
///   a = M(q)·q′,  b = M(q)·q″ + C(q, q′)·q′,  c = g(q)
/// (a, b, c from three inverse-dynamics calls: c = RNEA(q, 0, 0), a = RNEA(q, 0, q′) − c,
/// b = RNEA(q, q′, q″) − c). With the state x = ṡ² and the control u = s̈ (dx/ds = 2u), a
/// grid s_k = k/N gives x_{k+1} = x_k + 2Δ·u_k (Δ = 1/N) and at every grid point the
/// constraints, linear in (u, x):
///   |a_i·u + b_i·x + c_i| ≤ f·τ_max,i,   x·q′_i² ≤ v_max,i²,   x ≥ 0,
/// and the torque at the interval's far end with the same u (TOPP-RA's first-order
/// interpolation: a_i(s_{k+1})·u + b_i(s_{k+1})·(x + 2Δu) + c_i(s_{k+1}) within ±f·τ_max,i), so
/// the limit holds at both ends of every interval. Without it the torque passed f·τ_max by
/// 4 % between grid points on the paper path at N = 1000 (a jump of u at a switch).
/// Backward pass: the controllable sets K_N = {0}, K_k = {x : ∃u, (u, x) feasible at k and
/// x + 2Δu ∈ K_{k+1}} — each an interval, the projection on x of a convex polygon in (u, x).
/// The projection is computed exactly by Fourier–Motzkin elimination of u: every constraint
/// bounds u from below (u ≥ p_l + q_l·x) or above (u ≤ P_m + Q_m·x) or bounds x alone, and x
/// is feasible iff p_l + q_l·x ≤ P_m + Q_m·x for every pair (l, m): one linear inequality in x
/// per pair, i.e. an intersection of half-lines — the tiny 2-D LP of TOPP-RA solved in closed
/// form, O(n²) per grid point (about 4n² pairs with the far-end constraints). Forward pass
/// from x_0 = 0: the largest u that keeps
/// x_k + 2Δu in K_{k+1} (greedy, which is optimal because K_{k+1} is controllable). Then
/// ṡ_k = √x_k and t by dt = 2Δ/(ṡ_k + ṡ_{k+1}) (engine/control/tabulated_timing.hpp).
///
/// The limits hold at both ends of every interval with its u; between them the torque can pass
/// f·τ_max by a slack that shrinks with the grid (measured: docs/motors.md).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "posturelab/control/posture_path.hpp"
#include "posturelab/control/tabulated_timing.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/model/arm_model.hpp"

namespace posturelab {

/// Grid intervals N of the time-optimal retiming unless asked otherwise.
inline constexpr int kDefaultRetimeGrid = 1000;
/// Fewest and most grid intervals a retiming accepts.
inline constexpr int kMinRetimeGrid = 2;
inline constexpr int kMaxRetimeGrid = 1000000;
/// Most memory the per-grid-point coefficients a, b, c may take [bytes] (3n·(N + 1) doubles).
inline constexpr double kMaxRetimeBytes = 256.0 * 1024 * 1024;

/// The pairs of bounds on u = z̈ a retiming of `links` joints on `grid` intervals compares in
/// its backward pass, (2n + 1)²·N (every lower bound against every upper one at every grid
/// point, the far-end torque constraints included): what its time grows with, about 3 ns a
/// pair in a release build [-].
double retimePairs(int links, int grid);

/// What the motors allow.
struct MotorLimits {
  std::optional<Eigen::VectorXd> torque;  ///< τ_max,i [N·m] > 0, size n; nullopt: unlimited
  std::optional<Eigen::VectorXd> speed;   ///< v_max,i [rad/s] > 0, size n; nullopt: unlimited
  double torqueFraction = 1.0;            ///< f ∈ (0, 1]: the share of τ_max the timing may use
};

/// Which limit binds.
enum class LimitKind { Torque, Speed };

/// A stretch of the path where one joint's limit binds (active at every grid point in it).
struct LimitingInterval {
  double zBegin = 0.0;  ///< first grid point [-]
  double zEnd = 0.0;    ///< last grid point [-]
  int joint = 0;        ///< 0-based
  LimitKind kind = LimitKind::Torque;
};

/// The phase plane of a retiming (the classic figure: ż against z), at the grid points
/// z_k = k/N, every vector of size N + 1. All three curves are what the retimer itself works
/// with (x = ż²): profile ≤ controllable ≤ maximumVelocity at every k.
struct PhasePlane {
  std::vector<double> z;                ///< z_k = k/N [-]
  std::vector<double> profile;          ///< ż_k of the time-optimal timing [1/s]
  /// The maximum-velocity curve: √ of the largest x at z_k alone for which some u = z̈ keeps
  /// every joint within ±f·τ_max (|a_i u + b_i x + c_i| ≤ f·τ_max,i) and x·q′_i² ≤ v_max,i²;
  /// +∞ where nothing bounds it [1/s].
  std::vector<double> maximumVelocity;
  /// √ of the top of the controllable set K_k of the backward pass: the fastest ż at z_k from
  /// which the end is still reached at rest (with the far-end torque constraint) [1/s].
  std::vector<double> controllable;
};

/// Whether a retiming also returns its phase plane (one more projection per grid point).
enum class RetimeDetail { Timing, WithPhasePlane };

/// The answer of a retiming.
struct TimeOptimalTiming {
  std::shared_ptr<const TabulatedTiming> timing;  ///< z(t), for TimeScaling
  double duration = 0.0;          ///< T [s]
  double bangBangDuration = 0.0;  ///< the shortest paper bang-bang timing within the same limits [s]
  int grid = 0;                   ///< N intervals
  std::vector<LimitingInterval> limiting;  ///< where a limit binds, in order of z
  /// RetimeDetail::WithPhasePlane: the phase plane; empty vectors otherwise.
  PhasePlane phasePlane;
};

/// The fastest rest-to-rest z(t) of `path` for the arm `model` (no friction: validation refuses
/// time-optimal scenes with friction), within `limits` (at least one of torque and speed), on
/// `grid` intervals. Fails: InvalidInput for a grid outside [kMinRetimeGrid, kMaxRetimeGrid]
/// or over kMaxRetimeBytes, no limit or sizes that do not match; Infeasible when gravity alone
/// needs more than f·τ_max somewhere ("at z = 0.62 joint 1 needs 9.1 N·m to hold the arm
/// against gravity; 0.8 × 8 N·m is available") or no speed profile passes. `detail`: whether
/// the answer carries its PhasePlane.
Result<TimeOptimalTiming> timeOptimalTiming(const ArmModel& model, const PostureJacobian& map, const PosturePath& path,
                                            const MotorLimits& limits, int grid = kDefaultRetimeGrid,
                                            RetimeDetail detail = RetimeDetail::Timing);

/// How many times timeOptimalTiming has been called in this process, from every thread: what a
/// test counts to see that one run of a time-optimal scene retimes its path once.
long long retimeCount();

}  // namespace posturelab
