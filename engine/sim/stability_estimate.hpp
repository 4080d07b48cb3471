// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A cheap prediction of whether a closed loop will blow up (docs/design.md section 6): the spectral
/// radius ρ of the Jacobian Φ = ∂x_{k+1}/∂x_k of the sampled loop's one-control-step map about a
/// point of the desired trajectory; ρ > 1 means small errors grow every step.
///
/// The map. State x = (q, q̇) ∈ ℝ^{2n}. One control step computes τ from the controller at the
/// step's start, τ = τ(x) (Kp, Kv against the desired state, plus τ_ff for feedforward, or
/// computed torque's RNEA(q, q̇, q̈_d + Kv ė + Kp e)), holds it and lets the plant integrate
/// q̈ = f(q, q̇, τ) = M⁻¹(τ − c − g − B q̇) over `substeps` inner steps of its integrator:
/// x_{k+1} = Ψ(x_k, τ(x_k)). The point is the desired state (q_d, q̇_d) with q̈_d; there
/// τ(x_d) = τ₀ is the operating torque (τ_ff for feedforward and open loop, 0 for PD).
/// Everything the arm adds is in Φ: gravity's stiffness ∂g/∂q (an upright arm falls), the
/// velocity terms ∂c/∂q̇ (Coriolis, with q̇_d ≠ 0) and ∂M⁻¹/∂q·(τ₀ − c − g) (acceleration).
///
/// Two ways to Φ, both here:
/// - stepJacobian(): central finite differences of the real step — RigidPlant::step under the
///   Controller, the same code the simulation runs — over the 2n state coordinates
///   (4n steps; ε = 1e-6·max(1, |x_j|) on q, 1e-5·max(1, |x_j|) on q̇; error ≈ 1e-13 on ρ for the paper's
///   arm). This is what estimateStability() reports.
/// - closedLoopStepMatrix(): a linear model formed once per point by finite differences of the
///   plant's acceleration, F_q = ∂f/∂q, F_q̇ = ∂f/∂q̇ (τ held at τ₀), and of the controller's
///   model for computed torque, then composed analytically for any gains (the stability map):
///   ẋ = A₀x + B_u τ, A₀ = [[0, I], [F_q, F_q̇]], B_u = [0; M⁻¹], τ = −K x with
///   - Pd and Feedforward: K = [Kp, Kv];
///   - ComputedTorque: K = M̂·[Kp, Kv] − [∂ID̂/∂q, ∂ID̂/∂q̇] (ID̂ the controller's inverse dynamics
///     at the commanded q̈_d): A = [[0, I], [−Kp, −Kv]] when the model is exact;
///   - OpenLoop: K = 0, the free arm (position modes at exactly 1 at rest without gravity:
///     "marginal").
///   One inner step of h = dt/substeps is x⁺ = P·x + Q·τ with
///   - Euler:         P = I + hA₀,  Q = h·B_u
///   - semi-implicit: q̇⁺ = (I + hF_q̇)q̇ + hF_q q + hM⁻¹τ, q⁺ = q + h·q̇⁺ (the split update)
///   - RK4:           P = Σ_{k≤4} (hA₀)^k/k!,  Q = h·Σ_{k≤3} (hA₀)^k/(k+1)!·B_u
///   and Φ = P^s − (Σ_{j<s} P^j)·Q·K. For one Euler or semi-implicit step this is the Jacobian of
///   the real step (to the difference steps, ≈ 1e-11 relative); for RK4 it is exact at rest and,
///   with the trajectory moving, off by the change of the arm's Jacobian over the stages' h·q̇_d
///   (3e-4 relative on the paper's arm mid-path). Tested against stepJacobian.
///   Holding τ is why RK4's Φ is not the Taylor polynomial of dt·A: the held torque limits the step.
///
/// Labels (classifyStability): stable ρ < 1 − kStabilityTolerance; marginal |ρ − 1| ≤
/// kStabilityTolerance ("errors neither grow nor decay": the paper's gains under explicit Euler,
/// where Kv = dt·Kp puts every mode on |λ| = 1); unstable ρ > 1 + kStabilityTolerance.
///
/// The Box2D plant has no repeatable step from a given state at finite-difference precision (single
/// precision, and reset() cold-starts its iterative solver), so its loop is estimated with the exact
/// rigid plant under semi-implicit Euler at the controller period, which is how Box2D integrates.

#include <string>
#include <string_view>
#include <variant>

#include <Eigen/Core>

#include "posturelab/core/run_control.hpp"
#include "posturelab/model/arm_model.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// Largest arm the estimate is computed for: the eigen-decomposition of a 2n × 2n matrix is
/// O(n³) (≈ 0.1 s at n = 150). Larger arms get no estimate (a failure naming the limit).
inline constexpr int kMaxStabilityEstimateLinks = 150;

/// ρ within this of 1 is marginal (round-off on the exactly-1 modes) [-].
inline constexpr double kStabilityTolerance = 1e-9;

/// What ρ says about the loop (see @file).
enum class StabilityLabel {
  Stable,    ///< ρ < 1 − kStabilityTolerance: errors decay
  Marginal,  ///< |ρ − 1| ≤ kStabilityTolerance: errors neither grow nor decay
  Unstable,  ///< ρ > 1 + kStabilityTolerance: errors grow
};
/// "stable", "marginal", "unstable".
std::string_view toString(StabilityLabel label);
/// The label of a spectral radius ρ [-].
StabilityLabel classifyStability(double spectralRadius);
/// ρ with enough digits to see which side of 1 it is: "1" (exactly), "1 − 2.7e-5",
/// "1 + 1.6e-2" for |ρ − 1| < 0.1 (two significant digits of the difference), else "%.4g" ("3.062").
/// `minus` is the minus sign to use (ASCII "-" for files, "−" for people).
std::string formatSpectralRadius(double spectralRadius, std::string_view minus = "\u2212");

/// Result of the estimate.
struct StabilityEstimate {
  double spectralRadius = 0.0;  ///< ρ(Φ) of one control step [-]
  StabilityLabel label = StabilityLabel::Stable;
  /// The continuous loop's fastest mode |s|max [1/s], for the warning (|s|·dt ≳ 1 is trouble);
  /// computed only when unstable, 0 otherwise.
  double fastestRate = 0.0;
  /// Empty unless unstable; otherwise one sentence for the user.
  std::string warning;
};

/// Everything the estimate needs: the loop and the point of the desired trajectory.
struct StabilityProblem {
  const ArmModel* plant = nullptr;       ///< the simulated arm
  const ArmModel* controller = nullptr;  ///< the controller's model (τ_ff, computed torque)
  Eigen::VectorXd posture;               ///< q_d [rad] to linearize about, size n
  Eigen::VectorXd velocity;              ///< q̇_d [rad/s], size n; empty: at rest
  Eigen::VectorXd acceleration;          ///< q̈_d [rad/s²], size n; empty: zero
  ControllerType type = ControllerType::Feedforward;
  Eigen::VectorXd kp, kv;                ///< per-joint gains, size n
  double dt = 0.005;                     ///< control step [s]
  IntegratorType integrator = IntegratorType::Euler;
  int substeps = 1;                      ///< inner plant steps per control step
  /// Cancel: read between the samples of estimatePathStability (each costs 2n one-step maps
  /// of `substeps` plant steps): when set, it stops and fails (cancelled). Progress: unused.
  RunControl control;
};

/// The gain-free part of the loop about a point (see this file's description), formed once by finite differences.
struct LoopLinearization {
  Eigen::MatrixXd Fq;     ///< ∂q̈/∂q at the held operating torque [1/s²], n × n
  Eigen::MatrixXd Fqd;    ///< ∂q̈/∂q̇ [1/s], n × n
  Eigen::MatrixXd Minv;   ///< ∂q̈/∂τ = M⁻¹ of the plant [1/(kg·m²)], n × n
  Eigen::MatrixXd Mc;     ///< the controller model's M̂ (computed torque), n × n
  Eigen::MatrixXd Kc;     ///< −[∂ID̂/∂q, ∂ID̂/∂q̇] at the commanded q̈_d (computed torque), n × 2n
};

/// Checks sizes, dt and the link limit; the reason when the estimate cannot be made.
Result<std::monostate> checkStabilityProblem(const StabilityProblem& problem);

/// Central finite differences of the real one-control-step map (see this file's description), 2n × 2n.
Eigen::MatrixXd stepJacobian(const StabilityProblem& problem);
/// The gain-free linear model at the problem's point.
LoopLinearization linearizeLoop(const StabilityProblem& problem);
/// Φ for the problem's gains, integrator, dt and substeps from a linearization of its point.
Eigen::MatrixXd closedLoopStepMatrix(const LoopLinearization& linearization, const StabilityProblem& problem);
/// closedLoopStepMatrix(linearizeLoop(problem), problem).
Eigen::MatrixXd closedLoopStepMatrix(const StabilityProblem& problem);
/// max |λ| over the eigenvalues of a square matrix.
double spectralRadius(const Eigen::MatrixXd& matrix);

/// ρ of stepJacobian(problem), its label and a warning when unstable; fails on inconsistent
/// sizes or n > kMaxStabilityEstimateLinks. Each thread remembers its last answer with what it
/// depends on (both models by value, point, gains, controller, integrator, dt, substeps): the
/// same problem again is answered from it, the same numbers without the 4n steps and the
/// eigenvalues (simulate()'s start estimate and its path's first sample are the same problem).
Result<StabilityEstimate> estimateStability(const StabilityProblem& problem);

}  // namespace posturelab
