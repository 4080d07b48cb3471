// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A cheap prediction of whether a closed loop will blow up (DESIGN.md section 6): linearize
/// the sampled closed loop about a posture at rest and take the spectral radius of its
/// one-control-step matrix Φ; ρ(Φ) > 1 means small errors grow every step.
///
/// State x = (δq, δq̇) ∈ ℝ^{2n}. The plant about rest is ẋ = A₀x + B_u·τ with
/// A₀ = [[0, I], [0, −M⁻¹B]], B_u = [0; M⁻¹] (M the plant's mass matrix at the posture, B its
/// joint friction). The controller, sampled at the start of each control step and held
/// (exactly as the simulation does it), is τ = −K·x:
/// - Pd and Feedforward (same linearization: τ_ff does not depend on the state):
///   K = [Kp, Kv], so the continuous loop is A = [[0, I], [−M⁻¹Kp, −M⁻¹(Kv + B)]];
/// - ComputedTorque: K = [M̂Kp, M̂Kv − B̂] (M̂, B̂ the controller's model), A = [[0, I], [−Kp, −Kv]]
///   when the model is exact;
/// - OpenLoop: K = 0, the free arm. Its position modes have eigenvalue exactly 1 for every
///   integrator (a position error neither grows nor decays; with zero friction the velocity
///   modes are 1 too), so ρ = 1: "marginal", never a warning by itself.
/// Each control step is `substeps` inner steps of h = dt/substeps with τ held; one inner step is
/// x⁺ = P·x + Q·τ with
/// - Euler:        P = I + hA₀,  Q = h·B_u
/// - semi-implicit: q̇⁺ = (I − hM⁻¹B)q̇ + hM⁻¹τ, q⁺ = q + h·q̇⁺ (the split update)
/// - RK4:          P = Σ_{k≤4} (hA₀)^k/k!,  Q = h·Σ_{k≤3} (hA₀)^k/(k+1)!·B_u (RK4 is exactly the
///                 4th-order Taylor polynomial on a linear system with held input)
/// and Φ = P^s − (Σ_{j<s} P^j)·Q·K. With s = 1 and Euler, Φ = I + dt·A, the textbook form.
/// Holding τ is why RK4's Φ is *not* the Taylor polynomial of dt·A: the held torque is what
/// limits the step, and the estimate follows the simulation, not an idealised integrator.

#include <string>

#include <Eigen/Core>

#include "engine/model/arm_model.hpp"
#include "engine/core/result.hpp"
#include "engine/model/simulation_settings.hpp"

namespace posturelab {

/// Largest arm the estimate is computed for: the eigen-decomposition of a 2n × 2n matrix is
/// O(n³) (≈ 0.1 s at n = 150). Larger arms get no estimate (a failure naming the limit).
inline constexpr int kMaxStabilityEstimateLinks = 150;

/// Result of the estimate.
struct StabilityEstimate {
  double spectralRadius = 0.0;  ///< ρ(Φ) of one control step [-]
  /// ρ of the continuous-time loop's fastest mode |s|max [1/s], for the hint (|s|·dt ≳ 1 is trouble).
  double fastestRate = 0.0;
  /// Empty when ρ ≤ 1 + kStabilityTolerance; otherwise one sentence for the user.
  std::string warning;
  bool stable() const { return warning.empty(); }
};

/// ρ above 1 by less than this is taken as marginal (round-off on the exactly-1 modes).
inline constexpr double kStabilityTolerance = 1e-9;

/// Everything the estimate needs.
struct StabilityProblem {
  const ArmModel* plant = nullptr;       ///< the simulated arm (M, B)
  const ArmModel* controller = nullptr;  ///< the controller's model (computed torque's M̂, B̂)
  Eigen::VectorXd posture;               ///< joint angles q₀ [rad] to linearize about, size n
  ControllerType type = ControllerType::Feedforward;
  Eigen::VectorXd kp, kv;                ///< per-joint gains, size n
  double dt = 0.005;                     ///< control step [s]
  IntegratorType integrator = IntegratorType::Euler;
  int substeps = 1;                      ///< inner plant steps per control step
};

/// The one-control-step matrix Φ ∈ ℝ^{2n×2n} of the linearized sampled loop (see the file comment).
Eigen::MatrixXd closedLoopStepMatrix(const StabilityProblem& problem);

/// ρ(Φ) with a warning above 1; fails on inconsistent sizes or n > kMaxStabilityEstimateLinks.
Result<StabilityEstimate> estimateStability(const StabilityProblem& problem);

}  // namespace posturelab
