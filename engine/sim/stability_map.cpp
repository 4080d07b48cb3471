// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/core/number_text.hpp"
#include "engine/sim/stability_map.hpp"

#include <cmath>
#include <sstream>

#include "engine/control/desired_trajectory.hpp"
#include "engine/sim/simulation.hpp"

namespace posturelab {
namespace {

}  // namespace

Result<std::vector<double>> axisValues(const GainAxis& axis, const std::string& name) {
  if (!std::isfinite(axis.from) || !std::isfinite(axis.to)) return fail(name + ": the ends must be finite numbers");
  if (axis.count < 1 || axis.count > kMaxStabilityMapAxis)
    return fail(name + ": the number of values must be 1 … " + std::to_string(kMaxStabilityMapAxis) + " (got " +
                std::to_string(axis.count) + ")");
  if (axis.from < 0.0 || axis.to < 0.0)
    return fail(name + ": gains must not be negative (got " + formatNumber(axis.from) + ":" + formatNumber(axis.to) + ")");
  if (axis.logarithmic && (axis.from <= 0.0 || axis.to <= 0.0))
    return fail(name + ": a log-spaced axis needs positive ends (got " + formatNumber(axis.from) + ":" + formatNumber(axis.to) + ")");
  std::vector<double> values(static_cast<std::size_t>(axis.count));
  for (int k = 0; k < axis.count; ++k) {
    const double u = axis.count == 1 ? 0.0 : static_cast<double>(k) / (axis.count - 1);
    // linear: a + u(b − a); log: a·(b/a)^u. The last value is b exactly.
    values[static_cast<std::size_t>(k)] =
        k == axis.count - 1 && axis.count > 1 ? axis.to
        : axis.logarithmic                    ? axis.from * std::pow(axis.to / axis.from, u)
                                              : axis.from + u * (axis.to - axis.from);
  }
  return values;
}

Result<std::vector<StabilityMap>> computeStabilityMaps(const Scene& scene, const std::vector<double>& kp,
                                                       const std::vector<double>& kv,
                                                       const std::vector<IntegratorType>& integrators,
                                                       const std::atomic<bool>* cancel,
                                                       const StabilityMapProgress& progress) {
  if (auto valid = validateScene(scene); !valid) return valid.failure();
  auto model = scene.armModel();
  if (!model) return model.failure();
  auto plantModel = scene.plantArmModel();
  if (!plantModel) return plantModel.failure();
  const int n = model->links();
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  DesiredState desired(n);
  trajectory.evaluate(0.0, desired);

  StabilityProblem problem;
  problem.plant = &plantModel.value();
  problem.controller = &model.value();
  problem.posture = desired.q;
  problem.velocity = desired.qd;
  problem.acceleration = desired.qdd;
  problem.type = scene.controller.type;
  problem.kp = Eigen::VectorXd::Zero(n);
  problem.kv = Eigen::VectorXd::Zero(n);
  problem.dt = scene.simulation.dt;
  problem.substeps = scene.simulation.substeps;
  if (auto checked = checkStabilityProblem(problem); !checked) return checked.failure();
  const LoopLinearization linearization = linearizeLoop(problem);

  const long long total = static_cast<long long>(integrators.size() * kp.size() * kv.size());
  long long done = 0;
  std::vector<StabilityMap> maps;
  for (IntegratorType integrator : integrators) {
    StabilityMap map;
    map.integrator = integrator;
    map.kp = kp;
    map.kv = kv;
    map.rho.resize(kp.size() * kv.size());
    problem.integrator = integrator;
    for (std::size_t i = 0; i < kp.size(); ++i) {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return fail(FailureKind::Cancelled, "cancelled");
      problem.kp.setConstant(kp[i]);
      for (std::size_t j = 0; j < kv.size(); ++j) {
        problem.kv.setConstant(kv[j]);
        map.rho[i * kv.size() + j] = spectralRadius(closedLoopStepMatrix(linearization, problem));
      }
      done += static_cast<long long>(kv.size());
      if (progress) progress(done, total);
    }
    maps.push_back(std::move(map));
  }
  return maps;
}

std::optional<SuggestedGains> largestStableGains(const StabilityMap& map) {
  std::optional<SuggestedGains> best;
  for (std::size_t i = 0; i < map.kp.size(); ++i) {
    for (std::size_t j = 0; j < map.kv.size(); ++j) {
      const double rho = map.at(i, j);
      if (classifyStability(rho) != StabilityLabel::Stable) continue;
      if (!best || map.kp[i] > best->kp || (map.kp[i] == best->kp && rho < best->rho))
        best = SuggestedGains{map.kp[i], map.kv[j], rho};
    }
  }
  return best;
}

}  // namespace posturelab
