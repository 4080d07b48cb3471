// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/stability_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "posturelab/control/controller.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/forward_dynamics.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"
#include "posturelab/plant/rigid_plant.hpp"
#include "posturelab/sim/stability_problem_key.hpp"

namespace posturelab {
namespace {

/// Relative finite-difference steps on q and q̇ (central differences: truncation ε², round-off
/// 1e-16/ε; measured on the paper's arm these leave ≈ 1e-13 on ρ).
constexpr double kPositionStep = 1e-6;
constexpr double kVelocityStep = 1e-5;

Eigen::MatrixXd massAt(const ArmModel& model, const Eigen::VectorXd& q) {
  DynamicsWorkspace workspace(model);
  Eigen::MatrixXd M(model.links(), model.links());
  massMatrix(model, workspace, q, M);
  return M;
}

/// X^s by repeated squaring.
Eigen::MatrixXd power(Eigen::MatrixXd x, int s) {
  Eigen::MatrixXd result = Eigen::MatrixXd::Identity(x.rows(), x.cols());
  while (s > 0) {
    if (s & 1) result = result * x;
    s >>= 1;
    if (s > 0) x = x * x;
  }
  return result;
}

/// The desired state of the problem's point.
DesiredState desiredAt(const StabilityProblem& p) {
  const int n = static_cast<int>(p.posture.size());
  DesiredState desired(n);
  desired.q = p.posture;
  desired.qd = p.velocity.size() == n ? p.velocity : Eigen::VectorXd::Zero(n);
  desired.qdd = p.acceleration.size() == n ? p.acceleration : Eigen::VectorXd::Zero(n);
  return desired;
}

/// τ_ff = ID̂(q_d, q̇_d, q̈_d) of the controller's model (what FeedforwardTorque computes).
Eigen::VectorXd feedforwardAt(const StabilityProblem& p, const DesiredState& desired) {
  DynamicsWorkspace workspace(*p.controller);
  Eigen::VectorXd tau(desired.q.size());
  inverseDynamics(*p.controller, workspace, desired.q, desired.qd, desired.qdd, tau);
  return tau;
}

double stepSize(double base, double x) { return base * std::max(1.0, std::abs(x)); }

/// The last estimate made on a thread and the problem it answers. simulate() asks for the
/// start's estimate and then for the path's first sample, which is the same point.
struct RememberedEstimate {
  StabilityProblemKey problem;
  Result<StabilityEstimate> estimate;
};

thread_local std::optional<RememberedEstimate> lastEstimate;

Result<StabilityEstimate> computeEstimate(const StabilityProblem& p);

}  // namespace

std::string_view toString(StabilityLabel label) {
  switch (label) {
    case StabilityLabel::Stable: return "stable";
    case StabilityLabel::Marginal: return "marginal";
    case StabilityLabel::Unstable: return "unstable";
  }
  return "unknown";
}

StabilityLabel classifyStability(double rho) {
  if (!(rho <= 1.0 + kStabilityTolerance)) return StabilityLabel::Unstable;  // also NaN
  if (rho < 1.0 - kStabilityTolerance) return StabilityLabel::Stable;
  return StabilityLabel::Marginal;
}

std::string formatSpectralRadius(double rho, std::string_view minus) {
  char buffer[64];
  if (!std::isfinite(rho)) return "not finite";
  const double difference = rho - 1.0;
  if (difference == 0.0) return "1";
  if (std::abs(difference) >= 0.1) {
    std::snprintf(buffer, sizeof buffer, "%.4g", rho);
    return buffer;
  }
  // two significant digits of |ρ − 1|, exponent without padding: 2.7e-05 → 2.7e-5
  std::snprintf(buffer, sizeof buffer, "%.2g", std::abs(difference));
  std::string magnitude = buffer;
  if (const auto e = magnitude.find("e-0"); e != std::string::npos) magnitude.erase(e + 2, 1);
  return "1 " + std::string(difference < 0 ? minus : std::string_view("+")) + " " + magnitude;
}

Result<std::monostate> checkStabilityProblem(const StabilityProblem& p) {
  if (p.plant == nullptr || p.controller == nullptr) return fail("stability estimate: no arm model");
  const int n = p.plant->links();
  if (n > kMaxStabilityEstimateLinks)
    return fail("stability estimate: skipped for " + std::to_string(n) + " links (limit " +
                std::to_string(kMaxStabilityEstimateLinks) + ")");
  if (p.controller->links() != n || p.posture.size() != n || p.kp.size() != n || p.kv.size() != n ||
      (p.velocity.size() != 0 && p.velocity.size() != n) || (p.acceleration.size() != 0 && p.acceleration.size() != n))
    return fail("stability estimate: sizes of model, posture and gains differ");
  if (!(p.dt > 0.0) || !std::isfinite(p.dt)) return fail("stability estimate: dt must be positive and finite");
  return std::monostate{};
}

Eigen::MatrixXd stepJacobian(const StabilityProblem& p) {
  const int n = p.plant->links();
  const DesiredState desired = desiredAt(p);
  const Eigen::VectorXd tauFf = feedforwardAt(p, desired);
  Controller controller(*p.controller, p.type, p.kp, p.kv);
  RigidPlant plant(*p.plant, p.integrator, p.substeps);
  Eigen::VectorXd q(n), qd(n), tau(n), plus(2 * n);
  // x_{k+1} = Ψ(x_k, τ(x_k)): the controller's torque at the step's start, held by the plant.
  auto step = [&](Eigen::Ref<Eigen::VectorXd> out) {
    controller.torque(desired, tauFf, q, qd, tau);
    plant.reset(q, qd);
    plant.step(tau, p.dt);
    out.head(n) = plant.q();
    out.tail(n) = plant.qd();
  };
  Eigen::MatrixXd J(2 * n, 2 * n);
  for (int j = 0; j < 2 * n; ++j) {
    const bool position = j < n;
    const int i = position ? j : j - n;
    const double x = position ? desired.q[i] : desired.qd[i];
    const double h = stepSize(position ? kPositionStep : kVelocityStep, x);
    q = desired.q;
    qd = desired.qd;
    (position ? q : qd)[i] = x + h;
    step(plus);
    (position ? q : qd)[i] = x - h;
    step(J.col(j));
    J.col(j) = (plus - J.col(j)) / (2.0 * h);
  }
  return J;
}

LoopLinearization linearizeLoop(const StabilityProblem& p) {
  const int n = p.plant->links();
  const DesiredState desired = desiredAt(p);
  const Eigen::VectorXd tauFf = feedforwardAt(p, desired);
  // The operating torque τ₀ = τ(x_d), held while the plant's acceleration is differentiated.
  Controller controller(*p.controller, p.type, p.kp, p.kv);
  Eigen::VectorXd tau0(n);
  controller.torque(desired, tauFf, desired.q, desired.qd, tau0);

  LoopLinearization L;
  L.Minv = massAt(*p.plant, desired.q).ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  L.Fq.resize(n, n);
  L.Fqd.resize(n, n);
  DynamicsWorkspace plantWs(*p.plant);
  Eigen::VectorXd q = desired.q, qd = desired.qd, plus(n), minus(n);
  for (int i = 0; i < n; ++i) {
    const double h = stepSize(kPositionStep, desired.q[i]);
    q[i] = desired.q[i] + h;
    forwardDynamics(*p.plant, plantWs, q, qd, tau0, plus);
    q[i] = desired.q[i] - h;
    forwardDynamics(*p.plant, plantWs, q, qd, tau0, minus);
    q[i] = desired.q[i];
    L.Fq.col(i) = (plus - minus) / (2.0 * h);
    const double hv = stepSize(kVelocityStep, desired.qd[i]);
    qd[i] = desired.qd[i] + hv;
    forwardDynamics(*p.plant, plantWs, q, qd, tau0, plus);
    qd[i] = desired.qd[i] - hv;
    forwardDynamics(*p.plant, plantWs, q, qd, tau0, minus);
    qd[i] = desired.qd[i];
    L.Fqd.col(i) = (plus - minus) / (2.0 * hv);
  }
  if (p.type == ControllerType::ComputedTorque) {
    L.Mc = massAt(*p.controller, desired.q);
    // Kc = −∂ID̂(q, q̇, a)/∂x at the fixed command a = q̈_d.
    L.Kc.resize(n, 2 * n);
    DynamicsWorkspace controllerWs(*p.controller);
    for (int j = 0; j < 2 * n; ++j) {
      const bool position = j < n;
      const int i = position ? j : j - n;
      Eigen::VectorXd& v = position ? q : qd;
      const double x = v[i];
      const double h = stepSize(position ? kPositionStep : kVelocityStep, x);
      v[i] = x + h;
      inverseDynamics(*p.controller, controllerWs, q, qd, desired.qdd, plus);
      v[i] = x - h;
      inverseDynamics(*p.controller, controllerWs, q, qd, desired.qdd, minus);
      v[i] = x;
      L.Kc.col(j) = -(plus - minus) / (2.0 * h);
    }
  }
  return L;
}

Eigen::MatrixXd closedLoopStepMatrix(const LoopLinearization& L, const StabilityProblem& p) {
  const int n = static_cast<int>(L.Minv.rows());
  const int s = p.substeps < 1 ? 1 : p.substeps;
  const double h = p.dt / s;

  // ẋ = A₀x + B_u τ about the point.
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A0.topRightCorner(n, n).setIdentity();
  A0.bottomLeftCorner(n, n) = L.Fq;
  A0.bottomRightCorner(n, n) = L.Fqd;
  Eigen::MatrixXd Bu = Eigen::MatrixXd::Zero(2 * n, n);
  Bu.bottomRows(n) = L.Minv;

  // One inner step x⁺ = P x + Q τ.
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2 * n, 2 * n);
  Eigen::MatrixXd P, Q;
  switch (p.integrator) {
    case IntegratorType::Euler:
      P = I2 + h * A0;
      Q = h * Bu;
      break;
    case IntegratorType::SemiImplicitEuler: {
      // q̇⁺ = q̇ + h(F_q q + F_q̇ q̇ + M⁻¹τ);  q⁺ = q + h q̇⁺.
      const Eigen::MatrixXd velocityRow = Eigen::MatrixXd::Identity(n, n) + h * L.Fqd;
      P.resize(2 * n, 2 * n);
      P.bottomLeftCorner(n, n) = h * L.Fq;
      P.bottomRightCorner(n, n) = velocityRow;
      P.topLeftCorner(n, n) = Eigen::MatrixXd::Identity(n, n) + h * h * L.Fq;
      P.topRightCorner(n, n) = h * velocityRow;
      Q.resize(2 * n, n);
      Q.topRows(n) = h * h * L.Minv;
      Q.bottomRows(n) = h * L.Minv;
      break;
    }
    case IntegratorType::Rk4: {
      // P = I + hA₀ + (hA₀)²/2 + (hA₀)³/6 + (hA₀)⁴/24;  Q = h (I + hA₀/2 + (hA₀)²/6 + (hA₀)³/24) B_u.
      const Eigen::MatrixXd X = h * A0;
      const Eigen::MatrixXd X2 = X * X;
      const Eigen::MatrixXd X3 = X2 * X;
      P = I2 + X + X2 / 2.0 + X3 / 6.0 + X3 * X / 24.0;
      Q = h * (I2 + X / 2.0 + X2 / 6.0 + X3 / 24.0) * Bu;
      break;
    }
  }

  // τ = τ₀ − K δx.
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, 2 * n);
  switch (p.type) {
    case ControllerType::Feedforward:
    case ControllerType::Pd:
      K.leftCols(n) = p.kp.asDiagonal();
      K.rightCols(n) = p.kv.asDiagonal();
      break;
    case ControllerType::ComputedTorque:
      // τ = ID̂(q, q̇, q̈_d + Kv ė + Kp e): K = M̂[Kp, Kv] − ∂ID̂/∂x.
      K.leftCols(n) = L.Mc * p.kp.asDiagonal();
      K.rightCols(n) = L.Mc * p.kv.asDiagonal();
      K += L.Kc;
      break;
    case ControllerType::OpenLoop:
      break;
  }

  // [[P, Q], [0, I]]^s = [[P^s, Σ_{j<s} P^j Q], [0, I]].
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Identity(3 * n, 3 * n);
  augmented.topLeftCorner(2 * n, 2 * n) = P;
  augmented.topRightCorner(2 * n, n) = Q;
  const Eigen::MatrixXd composite = power(augmented, s);
  return composite.topLeftCorner(2 * n, 2 * n) - composite.topRightCorner(2 * n, n) * K;
}

Eigen::MatrixXd closedLoopStepMatrix(const StabilityProblem& p) {
  return closedLoopStepMatrix(linearizeLoop(p), p);
}

double spectralRadius(const Eigen::MatrixXd& matrix) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(matrix, false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

Result<StabilityEstimate> estimateStability(const StabilityProblem& p) {
  if (auto checked = checkStabilityProblem(p); !checked) return checked.failure();
  if (lastEstimate && lastEstimate->problem.matches(p)) return lastEstimate->estimate;
  Result<StabilityEstimate> estimate = computeEstimate(p);
  lastEstimate.emplace(RememberedEstimate{StabilityProblemKey(p), estimate});
  return estimate;
}

namespace {

Result<StabilityEstimate> computeEstimate(const StabilityProblem& p) {
  const int n = p.plant->links();

  StabilityEstimate estimate;
  const Eigen::MatrixXd J = stepJacobian(p);
  if (!J.allFinite())
    return fail("stability estimate: the linearized loop is not finite (check masses and gains)");
  estimate.spectralRadius = spectralRadius(J);
  estimate.label = classifyStability(estimate.spectralRadius);

  if (!std::isfinite(estimate.spectralRadius))
    return fail("stability estimate: the linearized loop is not finite (check masses and gains)");
  if (estimate.label == StabilityLabel::Unstable) {
    // The continuous loop A = (Φ − I)/dt of explicit Euler at one substep: its fastest mode.
    StabilityProblem continuous = p;
    continuous.integrator = IntegratorType::Euler;
    continuous.substeps = 1;
    continuous.dt = 1.0;
    estimate.fastestRate =
        spectralRadius(closedLoopStepMatrix(continuous) - Eigen::MatrixXd::Identity(2 * n, 2 * n));
    std::ostringstream text;
    text.precision(6);
    text << "unstable at the start posture: spectral radius " << formatSpectralRadius(estimate.spectralRadius)
         << " > 1 for " << toString(p.type) << " with " << toString(p.integrator) << " at dt = " << p.dt << " s";
    if (p.substeps > 1) text << " (" << p.substeps << " substeps)";
    text << "; the fastest closed-loop mode is " << estimate.fastestRate
         << " 1/s (gains, gravity and the arm's inertia together): try a smaller dt";
    if (p.integrator != IntegratorType::Rk4) text << ", rk4";
    text << " or other gains";
    estimate.warning = text.str();
  }
  return estimate;
}

}  // namespace

}  // namespace posturelab
