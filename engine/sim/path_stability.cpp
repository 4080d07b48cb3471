// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/path_stability.hpp"

#include <atomic>
#include <cmath>

namespace posturelab {
namespace {

/// ρ of sample j. The start (j = 0) is simulate()'s own start estimate, remembered by
/// estimateStability; a later sample needs only ρ = max |λ(Φ)| of the real step's Jacobian —
/// estimateStability's number and failures, without the warning it writes for an unstable
/// point (the continuous loop's fastest mode: a second linearization and eigenvalue problem).
Result<double> sampleRadius(const StabilityProblem& problem, int j) {
  if (j == 0) {
    auto estimate = estimateStability(problem);
    if (!estimate) return estimate.failure();
    return estimate->spectralRadius;
  }
  const Eigen::MatrixXd J = stepJacobian(problem);
  const double rho = J.allFinite() ? spectralRadius(J) : 0.0;
  if (!J.allFinite() || !std::isfinite(rho))
    return fail("stability estimate: the linearized loop is not finite (check masses and gains)");
  return rho;
}

}  // namespace

Result<PathStability> estimatePathStability(const StabilityProblem& loop, const DesiredTrajectory& trajectory,
                                            int steps, int samples) {
  if (auto checked = checkStabilityProblem(loop); !checked) return checked.failure();
  const int n = loop.plant->links();
  if (n > kMaxPathStabilityLinks)
    return fail("stability along the path: skipped for " + std::to_string(n) + " links (limit " +
                std::to_string(kMaxPathStabilityLinks) + ")");
  if (samples < 1) return fail("stability along the path: needs at least one sample");
  if (trajectory.links() != n) return fail("stability along the path: trajectory and arm differ in size");

  PathStability result;
  StabilityProblem problem = loop;
  DesiredState desired(n);
  const double duration = trajectory.timing().duration();
  for (int j = 0; j <= samples; ++j) {
    if (loop.control.cancelled())
      return fail(FailureKind::Cancelled, "stability along the path: cancelled");
    const double t = duration * j / samples;
    trajectory.evaluate(t, desired);
    problem.posture = desired.q;
    problem.velocity = desired.qd;
    problem.acceleration = desired.qdd;
    auto radius = sampleRadius(problem, j);
    if (!radius) return radius.failure();
    if (j == 0 || *radius > result.spectralRadius) {
      result.spectralRadius = *radius;
      result.time = t;
      result.z = desired.z;
    }
    ++result.samples;
  }
  result.label = classifyStability(result.spectralRadius);
  // ρ^N without overflow: exp(N·ln ρ), capped.
  result.growth = std::exp(std::min(700.0, std::max(0, steps) * std::log(result.spectralRadius)));
  return result;
}

}  // namespace posturelab
