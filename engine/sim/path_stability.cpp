// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/path_stability.hpp"

#include <atomic>
#include <cmath>
#include <utility>
#include <vector>

#include "posturelab/sim/stability_problem_key.hpp"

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

/// One sample's ρ and the problem it answers.
struct RememberedSample {
  StabilityProblemKey problem;
  Result<double> radius;
};

/// The samples of the last path estimated on this thread: simulating the same scene again
/// (posturelab.simulate in a loop, the workbench re-running after an obstacle edit) asks the
/// same m + 1 problems, answered from here with the same bits; a changed gain, model, dt or path
/// changes every sample's problem and recomputes it.
thread_local std::vector<RememberedSample> lastPath;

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
  std::vector<RememberedSample> asked;
  bool remembered = lastPath.size() == static_cast<std::size_t>(samples) + 1;
  for (int j = 0; j <= samples; ++j) {
    if (loop.control.cancelled())
      return fail(FailureKind::Cancelled, "stability along the path: cancelled");
    const double t = duration * j / samples;
    trajectory.evaluate(t, desired);
    problem.posture = desired.q;
    problem.velocity = desired.qd;
    problem.acceleration = desired.qdd;
    const auto index = static_cast<std::size_t>(j);
    remembered = remembered && lastPath[index].problem.matches(problem);
    if (!remembered && asked.empty()) {
      // The first sample that differs: keep this path's problems from here on (the ones
      // before it are the remembered ones).
      asked.reserve(static_cast<std::size_t>(samples) + 1);
      for (std::size_t i = 0; i < index; ++i) asked.push_back(lastPath[i]);
    }
    const Result<double> radius = remembered ? lastPath[index].radius : sampleRadius(problem, j);
    if (!remembered) asked.push_back({StabilityProblemKey(problem), radius});
    if (!radius) {
      if (!remembered) lastPath.clear();
      return radius.failure();
    }
    if (j == 0 || *radius > result.spectralRadius) {
      result.spectralRadius = *radius;
      result.time = t;
      result.z = desired.z;
    }
    ++result.samples;
  }
  if (!asked.empty()) lastPath = std::move(asked);
  result.label = classifyStability(result.spectralRadius);
  // ρ^N without overflow: exp(N·ln ρ), capped.
  result.growth = std::exp(std::min(700.0, std::max(0, steps) * std::log(result.spectralRadius)));
  return result;
}

}  // namespace posturelab
