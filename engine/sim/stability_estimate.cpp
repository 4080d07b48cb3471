// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sim/stability_estimate.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "engine/dynamics/dynamics_workspace.hpp"
#include "engine/dynamics/mass_matrix.hpp"

namespace posturelab {
namespace {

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

double spectralRadiusOf(const Eigen::MatrixXd& matrix) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(matrix, false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

Eigen::MatrixXd closedLoopStepMatrix(const StabilityProblem& p) {
  const int n = p.plant->links();
  const int s = p.substeps < 1 ? 1 : p.substeps;
  const double h = p.dt / s;
  const Eigen::MatrixXd M = massAt(*p.plant, p.posture);
  const Eigen::MatrixXd Minv = M.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::MatrixXd MinvB = Minv * p.plant->frictions().asDiagonal();

  // ẋ = A₀x + B_u τ about rest.
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A0.topRightCorner(n, n).setIdentity();
  A0.bottomRightCorner(n, n) = -MinvB;
  Eigen::MatrixXd Bu = Eigen::MatrixXd::Zero(2 * n, n);
  Bu.bottomRows(n) = Minv;

  // One inner step x⁺ = P x + Q τ.
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2 * n, 2 * n);
  Eigen::MatrixXd P, Q;
  switch (p.integrator) {
    case IntegratorType::Euler:
      P = I2 + h * A0;
      Q = h * Bu;
      break;
    case IntegratorType::SemiImplicitEuler: {
      // q̇⁺ = (I − hM⁻¹B) q̇ + h M⁻¹ τ;  q⁺ = q + h q̇⁺.
      const Eigen::MatrixXd damp = Eigen::MatrixXd::Identity(n, n) - h * MinvB;
      P = I2;
      P.topRightCorner(n, n) = h * damp;
      P.bottomRightCorner(n, n) = damp;
      Q.resize(2 * n, n);
      Q.topRows(n) = h * h * Minv;
      Q.bottomRows(n) = h * Minv;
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

  // τ = −K x.
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, 2 * n);
  switch (p.type) {
    case ControllerType::Feedforward:
    case ControllerType::Pd:
      K.leftCols(n) = p.kp.asDiagonal();
      K.rightCols(n) = p.kv.asDiagonal();
      break;
    case ControllerType::ComputedTorque: {
      // τ = M̂(−Kp δq − Kv δq̇) + B̂ δq̇.
      const Eigen::MatrixXd Mc = massAt(*p.controller, p.posture);
      K.leftCols(n) = Mc * p.kp.asDiagonal();
      K.rightCols(n) = Mc * p.kv.asDiagonal();
      K.rightCols(n).diagonal() -= p.controller->frictions();
      break;
    }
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

Result<StabilityEstimate> estimateStability(const StabilityProblem& p) {
  if (p.plant == nullptr || p.controller == nullptr) return fail("stability estimate: no arm model");
  const int n = p.plant->links();
  if (n > kMaxStabilityEstimateLinks)
    return fail("stability estimate: skipped for " + std::to_string(n) + " links (limit " +
                std::to_string(kMaxStabilityEstimateLinks) + ")");
  if (p.controller->links() != n || p.posture.size() != n || p.kp.size() != n || p.kv.size() != n)
    return fail("stability estimate: sizes of model, posture and gains differ");
  if (!(p.dt > 0.0) || !std::isfinite(p.dt))
    return fail("stability estimate: dt must be positive and finite");

  StabilityEstimate estimate;
  estimate.spectralRadius = spectralRadiusOf(closedLoopStepMatrix(p));

  // The continuous loop A = A₀ − B_u K; its fastest mode |s| for the hint.
  StabilityProblem continuous = p;
  continuous.integrator = IntegratorType::Euler;
  continuous.substeps = 1;
  continuous.dt = 1.0;
  const Eigen::MatrixXd A = closedLoopStepMatrix(continuous) - Eigen::MatrixXd::Identity(2 * n, 2 * n);
  estimate.fastestRate = spectralRadiusOf(A);

  if (!std::isfinite(estimate.spectralRadius))
    return fail("stability estimate: the linearized loop is not finite (check masses and gains)");
  if (estimate.spectralRadius > 1.0 + kStabilityTolerance) {
    std::ostringstream text;
    text.precision(6);
    text << "unstable at the start posture: spectral radius " << estimate.spectralRadius
         << " > 1 for " << toString(p.type) << " with " << toString(p.integrator) << " at dt = "
         << p.dt << " s";
    if (p.substeps > 1) text << " (" << p.substeps << " substeps)";
    text << "; the fastest closed-loop mode (" << estimate.fastestRate
         << " 1/s, gains against the lightest inertia) is too fast for this step: try a smaller dt";
    if (p.integrator != IntegratorType::Rk4) text << ", rk4";
    text << " or smaller gains";
    estimate.warning = text.str();
  }
  return estimate;
}

}  // namespace posturelab
