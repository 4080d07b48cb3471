// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/path_stability.hpp"

#include <atomic>
#include <cmath>

namespace posturelab {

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
    auto estimate = estimateStability(problem);
    if (!estimate) return estimate.failure();
    if (j == 0 || estimate->spectralRadius > result.spectralRadius) {
      result.spectralRadius = estimate->spectralRadius;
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
