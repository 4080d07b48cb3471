// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"
#include "posturelab/sim/stability_map.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "posturelab/control/desired_trajectory.hpp"
#include "posturelab/model/scene_models.hpp"
#include "posturelab/sim/scene_stability.hpp"
#include "posturelab/sim/simulation.hpp"

namespace posturelab {
namespace {

/// Golden-section ratio (√5 − 1)/2 [-].
constexpr double kGolden = 0.6180339887498949;

/// ρ(Kp, Kv) of the linearized loop with uniform gains.
class LoopRho {
 public:
  LoopRho(const LoopLinearization& linearization, StabilityProblem& problem)
      : linearization_(linearization), problem_(problem) {}
  double operator()(double kp, double kv) {
    problem_.kp.setConstant(kp);
    problem_.kv.setConstant(kv);
    return spectralRadius(closedLoopStepMatrix(linearization_, problem_));
  }

 private:
  const LoopLinearization& linearization_;
  StabilityProblem& problem_;
};

/// The smallest ρ over Kv at one Kp, with its Kv, the width of the Kv interval it was found in,
/// and the grid Kv nearest to it.
struct KvMinimum {
  double kv = 0.0;
  double rho = 0.0;
  double bracket = 0.0;
  std::size_t index = 0;
};

/// Relative width of the golden section's Kv interval [-]: far below the Kp bisection's, so that
/// the Kp found is the bisection's to its bracket.
constexpr double kKvRelativeTolerance = 1e-10;
/// Grid Kv values either side of the last best one scanned at the next Kp of a bisection.
constexpr std::size_t kKvWindow = 2;

bool stable(double rho) { return classifyStability(rho) == StabilityLabel::Stable; }

/// min over Kv of ρ(kp, Kv): the best of the grid's Kv values kv[from … to], then golden section
/// on [kv_{j−1}, kv_{j+1}] around it (ρ taken as unimodal there) to kKvRelativeTolerance. With
/// `stopWhenStable`, returns as soon as a stable ρ is found (the bisection needs no more).
KvMinimum smallestRhoOverKv(LoopRho& rho, double kp, const std::vector<double>& kv, std::size_t from,
                            std::size_t to, bool stopWhenStable) {
  KvMinimum found{kv[from], rho(kp, kv[from]), 0.0, from};
  for (std::size_t j = from + 1; j <= to; ++j) {
    const double value = rho(kp, kv[j]);
    if (value < found.rho) found = {kv[j], value, 0.0, j};
  }
  if (kv.size() < 2 || (stopWhenStable && stable(found.rho))) return found;
  const std::size_t best = found.index;
  double lo = kv[best == 0 ? 0 : best - 1];
  double hi = kv[std::min(best + 1, kv.size() - 1)];
  const double width = kKvRelativeTolerance * std::max(std::abs(hi), std::abs(lo));
  // interior points a < b with (b − lo) = (hi − a) = φ·(hi − lo)
  double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
  double fa = rho(kp, a), fb = rho(kp, b);
  while (hi - lo > width) {
    if (stopWhenStable && (stable(fa) || stable(fb))) break;
    if (fa <= fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - kGolden * (hi - lo);
      fa = rho(kp, a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + kGolden * (hi - lo);
      fb = rho(kp, b);
    }
  }
  if (fa < found.rho) found = {a, fa, 0.0, best};
  if (fb < found.rho) found = {b, fb, 0.0, best};
  found.bracket = hi - lo;
  return found;
}

/// The grid's suggestion `grid` refined on the edge (computeStabilityMaps' comment);
/// "cancelled" when `control`'s cancel is set.
Result<SuggestedGains> refineSuggestion(const StabilityMap& map, const SuggestedGains& grid, LoopRho& rho,
                                        const RunControl& control) {
  const auto cancelled = [&control] { return control.cancelled(); };
  const std::size_t last = map.kv.size() - 1;
  // the minimum over Kv at `kp`, scanning the grid's Kv near the last best one
  std::size_t near = 0;
  const auto judge = [&](double kp, bool wholeGrid) {
    const std::size_t from = wholeGrid || near < kKvWindow ? 0 : near - kKvWindow;
    const std::size_t to = wholeGrid ? last : std::min(last, near + kKvWindow);
    const KvMinimum at = smallestRhoOverKv(rho, kp, map.kv, from, to, true);
    near = at.index;
    return at;
  };
  // lo: a stable Kp; next: the row above it, not (yet) known stable
  double lo = grid.kp;
  judge(lo, true);
  std::size_t next = static_cast<std::size_t>(std::find(map.kp.begin(), map.kp.end(), lo) - map.kp.begin()) + 1;
  // rows the grid's Kv values missed but the golden section finds stable
  while (next < map.kp.size()) {
    if (cancelled()) return fail(FailureKind::Cancelled, "cancelled");
    if (!stable(judge(map.kp[next], true).rho)) break;
    lo = map.kp[next];
    ++next;
  }
  double bracket = 0.0;
  if (next < map.kp.size()) {
    double hi = map.kp[next];
    while (hi - lo > kSuggestionRelativeTolerance * hi) {
      if (cancelled()) return fail(FailureKind::Cancelled, "cancelled");
      const double mid = 0.5 * (lo + hi);
      (stable(judge(mid, false).rho) ? lo : hi) = mid;
    }
    bracket = hi - lo;
  }
  // the suggestion: the smallest ρ over Kv at the last stable Kp, to full precision
  KvMinimum best = smallestRhoOverKv(rho, lo, map.kv, 0, last, false);
  if (!stable(best.rho)) best = {grid.kv, grid.rho, 0.0, 0};
  return SuggestedGains{lo, best.kv, best.rho, bracket, best.bracket};
}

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
                                                       const RunControl& control) {
  if (auto valid = validateScene(scene); !valid) return valid.failure();
  auto models = buildSceneModels(scene);
  if (!models) return models.failure();
  DesiredState desired(scene.links());
  makeDesiredTrajectory(scene).evaluate(0.0, desired);
  // The rigid plant at the control step dt, the gains set per grid point (zero until then),
  // the integrator per map.
  models->gains.kp.setZero();
  models->gains.kv.setZero();
  StabilityProblem problem = startStabilityProblem(scene, models->plant, models->controller, models->gains,
                                                   scene.controller.type, PlantType::Rigid, scene.simulation.dt,
                                                   desired);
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
      if (control.cancelled()) return fail(FailureKind::Cancelled, "cancelled");
      problem.kp.setConstant(kp[i]);
      for (std::size_t j = 0; j < kv.size(); ++j) {
        problem.kv.setConstant(kv[j]);
        map.rho[i * kv.size() + j] = spectralRadius(closedLoopStepMatrix(linearization, problem));
      }
      done += static_cast<long long>(kv.size());
      control.report(done, total);
    }
    if (const std::optional<SuggestedGains> grid = largestStableGains(map)) {
      LoopRho rho(linearization, problem);
      Result<SuggestedGains> refined = refineSuggestion(map, *grid, rho, control);
      if (!refined) return fail(refined.error());
      map.suggestion = *refined;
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
