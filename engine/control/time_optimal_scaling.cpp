// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/time_optimal_scaling.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "posturelab/core/number_text.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"

namespace posturelab {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Most pairs of bounds the backward pass may compare, (2n + 1)²·N: about 2 s here. Beyond it
/// the retiming is refused up front (an arm of 700 links at N = 1000), never left to hang.
constexpr double kMaxRetimePairs = 2e9;

/// a, b, c and q′ of every grid point, one column each (n × (N + 1)).
struct PathCoefficients {
  Eigen::MatrixXd a, b, c, dq;
};

PathCoefficients pathCoefficients(const ArmModel& model, const PostureJacobian& map, const PosturePath& path, int grid) {
  const int n = model.links();
  PathCoefficients out{Eigen::MatrixXd(n, grid + 1), Eigen::MatrixXd(n, grid + 1), Eigen::MatrixXd(n, grid + 1),
                       Eigen::MatrixXd(n, grid + 1)};
  DynamicsWorkspace workspace(model);
  Eigen::VectorXd q(n), dq(n), ddq(n), zero = Eigen::VectorXd::Zero(n), tau(n);
  const Eigen::MatrixX3d& J = map.jacobian();
  for (int k = 0; k <= grid; ++k) {
    const PathPoint point = path.evaluate(static_cast<double>(k) / grid);
    q.noalias() = J * point.eta;
    dq.noalias() = J * point.deta;
    ddq.noalias() = J * point.ddeta;
    // c = g(q); a = M q′; b = M q″ + C(q, q′) q′ (no friction: validation refuses it).
    inverseDynamics(model, workspace, q, zero, zero, out.c.col(k));
    inverseDynamics(model, workspace, q, zero, dq, tau);
    out.a.col(k) = tau - out.c.col(k);
    inverseDynamics(model, workspace, q, dq, ddq, tau);
    out.b.col(k) = tau - out.c.col(k);
    out.dq.col(k) = dq;
  }
  return out;
}

/// A bound on u that is linear in x: u ≥ p + q·x (lower) or u ≤ p + q·x (upper).
struct LineBound {
  double p = 0.0, q = 0.0;
  double at(double x) const { return p + q * x; }
};

/// The constraints of one grid interval on (u, x): bounds on u linear in x, and [xLow, xHigh].
class PointConstraints {
 public:
  explicit PointConstraints(int links) {
    lower_.reserve(2 * static_cast<std::size_t>(links) + 1);
    upper_.reserve(2 * static_cast<std::size_t>(links) + 1);
  }

  /// Grid point k: torques within ±F (F = f·τ_max, when given), x·q′² ≤ v² (when given), x ≥ 0;
  /// and for k < N the torques at the interval's other end s_{k+1} with the same u:
  /// a_{k+1}·u + b_{k+1}·(x + 2Δu) + c_{k+1} = (a_{k+1} + 2Δ·b_{k+1})·u + b_{k+1}·x + c_{k+1}
  /// (TOPP-RA's first-order interpolation: the torque of the interval holds at both its ends,
  /// so between grid points it can pass the limit only by the path's curvature, O(Δ²)).
  /// `farEnd` false: the constraints of grid point k alone (the maximum-velocity curve's).
  void build(const PathCoefficients& coefficients, int k, double delta, const Eigen::VectorXd* available,
             const Eigen::VectorXd* speed, bool farEnd = true) {
    lower_.clear();
    upper_.clear();
    xLow_ = 0.0;
    xHigh_ = kInfinity;
    feasible_ = true;
    const auto dq = coefficients.dq.col(k);
    const Eigen::Index n = dq.size();
    if (available != nullptr) {
      for (Eigen::Index i = 0; i < n; ++i)
        addTorque(coefficients.a(i, k), coefficients.b(i, k), coefficients.c(i, k), (*available)[i]);
      if (farEnd && k + 1 < coefficients.a.cols())
        for (Eigen::Index i = 0; i < n; ++i)
          addTorque(coefficients.a(i, k + 1) + 2.0 * delta * coefficients.b(i, k + 1), coefficients.b(i, k + 1),
                    coefficients.c(i, k + 1), (*available)[i]);
    }
    if (speed != nullptr)
      for (Eigen::Index i = 0; i < n; ++i)
        if (dq[i] != 0.0) {
          const double limit = (*speed)[i] / std::abs(dq[i]);
          xHigh_ = std::min(xHigh_, limit * limit);
        }
  }

  /// Adds x_next = x + 2Δu ∈ [low, high]: (low − x)/(2Δ) ≤ u ≤ (high − x)/(2Δ).
  void requireNext(double low, double high, double delta) {
    const double w = 1.0 / (2.0 * delta);
    lower_.push_back({low * w, -w});
    upper_.push_back({high * w, -w});
  }

  /// The projection on x: the x for which some u satisfies every bound (Fourier–Motzkin);
  /// false when empty.
  bool project(double& low, double& high) const {
    if (!feasible_) return false;
    low = xLow_;
    high = xHigh_;
    for (const LineBound& l : lower_)
      for (const LineBound& m : upper_) {
        // l.p + l.q x ≤ m.p + m.q x  ⇔  (l.q − m.q) x ≤ m.p − l.p
        // (compared by multiplying, dividing only when the bound moves: most pairs do not bind)
        const double alpha = l.q - m.q;
        const double beta = m.p - l.p + 1e-12 * (std::abs(m.p) + std::abs(l.p));
        if (alpha > 0.0) {
          if (beta < high * alpha) high = beta / alpha;
        } else if (alpha < 0.0) {
          if (beta < low * alpha) low = beta / alpha;
        } else if (beta < 0.0) {
          return false;
        }
      }
    return low <= high;
  }

  /// The largest u at x (min of the upper bounds, not below the largest lower bound).
  double largestControl(double x) const {
    double up = kInfinity, down = -kInfinity;
    for (const LineBound& m : upper_) up = std::min(up, m.at(x));
    for (const LineBound& l : lower_) down = std::max(down, l.at(x));
    return std::max(up, down);
  }

 private:
  /// −F ≤ a·u + b·x + c ≤ F as bounds on u (or on x alone when a is 0).
  void addTorque(double a, double b, double c, double F) {
    const double hi = F - c, lo = -F - c;
    const double scale = std::abs(a) + std::abs(b) + std::abs(c) + F;
    if (std::abs(a) > 1e-12 * scale) {
      const LineBound toHi{hi / a, -b / a}, toLo{lo / a, -b / a};
      upper_.push_back(a > 0.0 ? toHi : toLo);
      lower_.push_back(a > 0.0 ? toLo : toHi);
    } else {
      boundX(b, hi);    // b x ≤ F − c
      boundX(-b, -lo);  // −b x ≤ F + c
    }
  }

  /// β·x ≤ r.
  void boundX(double beta, double r) {
    const double tolerance = 1e-12 * std::abs(r);
    if (beta > 0.0) xHigh_ = std::min(xHigh_, r / beta);
    else if (beta < 0.0) xLow_ = std::max(xLow_, r / beta);
    else if (r < -tolerance) feasible_ = false;
  }

  std::vector<LineBound> lower_, upper_;
  double xLow_ = 0.0, xHigh_ = kInfinity;
  bool feasible_ = true;
};

/// The shortest T of the paper's bang-bang profile (z̈ = ±4/T², ż² = 8·min(z, 1 − z)/T²) whose
/// torque and speed stay within the limits at every grid point: with y = 1/T², τ = y·w + c with
/// w = ±4a + 8·min(z, 1 − z)·b, so each joint and point bounds y from above (|c| ≤ F checked).
double bangBangDuration(const PathCoefficients& coefficients, int grid, const Eigen::VectorXd* available,
                        const Eigen::VectorXd* speed) {
  double yMax = kInfinity;
  const Eigen::Index n = coefficients.a.rows();
  for (int k = 0; k <= grid; ++k) {
    const double z = static_cast<double>(k) / grid;
    const double m = std::min(z, 1.0 - z);
    for (const double sign : {1.0, -1.0}) {
      // z̈ = +4y before the middle, −4y after it; both at the middle.
      if ((sign > 0.0 && 2 * k > grid) || (sign < 0.0 && 2 * k < grid)) continue;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (available == nullptr) break;
        const double w = sign * 4.0 * coefficients.a(i, k) + 8.0 * m * coefficients.b(i, k);
        const double F = (*available)[i], c = coefficients.c(i, k);
        if (w > 0.0) yMax = std::min(yMax, (F - c) / w);
        else if (w < 0.0) yMax = std::min(yMax, (-F - c) / w);
      }
    }
    if (speed != nullptr)
      for (Eigen::Index i = 0; i < n; ++i) {
        const double dq2 = coefficients.dq(i, k) * coefficients.dq(i, k);
        if (m > 0.0 && dq2 > 0.0) yMax = std::min(yMax, (*speed)[i] * (*speed)[i] / (8.0 * m * dq2));
      }
  }
  return yMax > 0.0 && std::isfinite(yMax) ? 1.0 / std::sqrt(yMax) : 0.0;
}

/// Where a limit binds: at each grid point the joint whose torque (or speed) is closest to its
/// limit, when within 1e-6 of it; consecutive points of the same joint and kind make one interval.
std::vector<LimitingInterval> limitingIntervals(const PathCoefficients& coefficients, const std::vector<double>& x,
                                                const std::vector<double>& u, int grid,
                                                const Eigen::VectorXd* available, const Eigen::VectorXd* speed) {
  std::vector<LimitingInterval> out;
  const Eigen::Index n = coefficients.a.rows();
  for (int k = 0; k <= grid; ++k) {
    const double uk = k < grid ? u[static_cast<std::size_t>(k)] : u[static_cast<std::size_t>(grid - 1)];
    const double xk = x[static_cast<std::size_t>(k)];
    double best = 0.0;
    int joint = -1;
    LimitKind kind = LimitKind::Torque;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (available != nullptr) {
        const double tau = coefficients.a(i, k) * uk + coefficients.b(i, k) * xk + coefficients.c(i, k);
        const double ratio = std::abs(tau) / (*available)[i];
        if (ratio > best) best = ratio, joint = static_cast<int>(i), kind = LimitKind::Torque;
      }
      if (speed != nullptr) {
        const double ratio = std::abs(coefficients.dq(i, k)) * std::sqrt(xk) / (*speed)[i];
        if (ratio > best) best = ratio, joint = static_cast<int>(i), kind = LimitKind::Speed;
      }
    }
    if (joint < 0 || best < 1.0 - 1e-6) continue;
    const double z = static_cast<double>(k) / grid;
    if (!out.empty() && out.back().joint == joint && out.back().kind == kind &&
        std::abs(out.back().zEnd - (z - 1.0 / grid)) < 0.5 / grid) {
      out.back().zEnd = z;
    } else {
      out.push_back({z, z, joint, kind});
    }
  }
  return out;
}

}  // namespace

namespace {
/// The calls of timeOptimalTiming so far (retimeCount).
std::atomic<long long> retimings{0};
}  // namespace

long long retimeCount() { return retimings.load(std::memory_order_relaxed); }

double retimePairs(int links, int grid) { return (2.0 * links + 1.0) * (2.0 * links + 1.0) * grid; }

Result<TimeOptimalTiming> timeOptimalTiming(const ArmModel& model, const PostureJacobian& map, const PosturePath& path,
                                            const MotorLimits& limits, int grid, RetimeDetail detail) {
  retimings.fetch_add(1, std::memory_order_relaxed);
  const int n = model.links();
  if (grid < kMinRetimeGrid || grid > kMaxRetimeGrid)
    return fail("grid: must be between " + std::to_string(kMinRetimeGrid) + " and " + std::to_string(kMaxRetimeGrid) +
                " intervals (got " + std::to_string(grid) + ")");
  const double bytes = 4.0 * 8.0 * n * (grid + 1.0);
  if (bytes > kMaxRetimeBytes)
    return fail(FailureKind::Memory, "grid: " + std::to_string(grid) + " intervals for " + std::to_string(n) +
                                         " links need " + formatNumber(bytes / 1048576.0) + " MB, more than " +
                                         formatNumber(kMaxRetimeBytes / 1048576.0) + " MB; use a coarser grid");
  const double pairs = retimePairs(n, grid);
  if (pairs > kMaxRetimePairs)
    return fail(FailureKind::Memory, "grid: the time-optimal timing of " + std::to_string(n) + " links on " +
                                         std::to_string(grid) + " intervals compares " + formatNumber(pairs, 3) +
                                         " pairs of torque bounds, more than " + formatNumber(kMaxRetimePairs, 3) +
                                         "; use a coarser grid or fewer links");
  if (!limits.torque && !limits.speed) return fail("time-optimal timing needs a torque or a speed limit");
  if ((limits.torque && limits.torque->size() != n) || (limits.speed && limits.speed->size() != n))
    return fail("motor limits: expected " + std::to_string(n) + " joints");
  const double f = limits.torqueFraction;
  std::optional<Eigen::VectorXd> availableStore;
  if (limits.torque) availableStore = f * *limits.torque;
  const Eigen::VectorXd* available = availableStore ? &*availableStore : nullptr;
  const Eigen::VectorXd* speed = limits.speed ? &*limits.speed : nullptr;

  const PathCoefficients coefficients = pathCoefficients(model, map, path, grid);
  // Gravity alone: at rest (and so at both ends) |c_i| must be within f·τ_max,i.
  if (available != nullptr)
    for (int k = 0; k <= grid; ++k)
      for (int i = 0; i < n; ++i) {
        const double need = std::abs(coefficients.c(i, k));
        if (need > (*available)[i])
          return fail(FailureKind::Infeasible,
                      "at z = " + formatNumber(static_cast<double>(k) / grid, 3) + " joint " + std::to_string(i + 1) +
                          " needs " + formatNumber(need, 3) + " N*m to hold the arm against gravity; " +
                          formatNumber(f, 3) + " x " + formatNumber((*limits.torque)[i], 3) + " N*m is available");
      }

  const double delta = 1.0 / grid;
  std::vector<double> low(static_cast<std::size_t>(grid) + 1), high(static_cast<std::size_t>(grid) + 1);
  low[static_cast<std::size_t>(grid)] = high[static_cast<std::size_t>(grid)] = 0.0;  // K_N = {0}: at rest at the end
  PointConstraints constraints(n);
  // Backward pass: the controllable sets K_k.
  for (int k = grid - 1; k >= 0; --k) {
    const auto next = static_cast<std::size_t>(k + 1);
    constraints.build(coefficients, k, delta, available, speed);
    constraints.requireNext(low[next], high[next], delta);
    auto& lo = low[static_cast<std::size_t>(k)];
    auto& hi = high[static_cast<std::size_t>(k)];
    if (!constraints.project(lo, hi))
      return fail(FailureKind::Infeasible, "the path cannot be timed within the limits: no speed at z = " +
                                                 formatNumber(static_cast<double>(k) / grid, 3) +
                                                 " reaches the end at rest");
  }
  if (low[0] > 1e-12 * high[0])
    return fail(FailureKind::Infeasible, "the path cannot be timed within the limits: it cannot start from rest");
  // Forward pass: from rest, the largest u that stays controllable.
  std::vector<double> x(static_cast<std::size_t>(grid) + 1, 0.0), u(static_cast<std::size_t>(grid), 0.0);
  for (int k = 0; k < grid; ++k) {
    const auto i = static_cast<std::size_t>(k);
    constraints.build(coefficients, k, delta, available, speed);
    constraints.requireNext(low[i + 1], high[i + 1], delta);
    u[i] = constraints.largestControl(x[i]);
    x[i + 1] = std::clamp(x[i] + 2.0 * delta * u[i], low[i + 1], high[i + 1]);
    u[i] = (x[i + 1] - x[i]) / (2.0 * delta);
  }
  std::vector<double> s(static_cast<std::size_t>(grid) + 1), sdot(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k] = static_cast<double>(k) / grid;
    sdot[k] = std::sqrt(std::max(0.0, x[k]));
  }
  s.back() = 1.0;
  for (std::size_t k = 0; k + 1 < s.size(); ++k)
    if (!(sdot[k] + sdot[k + 1] > 0.0))
      return fail(FailureKind::Infeasible, "the path cannot be timed within the limits: the speed is 0 at z = " +
                                               formatNumber(s[k], 3) + " and z = " + formatNumber(s[k + 1], 3));
  TimeOptimalTiming out;
  out.grid = grid;
  out.limiting = limitingIntervals(coefficients, x, u, grid, available, speed);
  out.bangBangDuration = bangBangDuration(coefficients, grid, available, speed);
  if (detail == RetimeDetail::WithPhasePlane) {
    PhasePlane& plane = out.phasePlane;
    plane.z = s;
    plane.profile = sdot;
    plane.maximumVelocity.resize(s.size());
    plane.controllable.resize(s.size());
    for (int k = 0; k <= grid; ++k) {
      const auto i = static_cast<std::size_t>(k);
      // The maximum-velocity curve: the projection on x of grid point k's own constraints.
      constraints.build(coefficients, k, delta, available, speed, false);
      double lo = 0.0, hi = kInfinity;
      plane.maximumVelocity[i] = constraints.project(lo, hi) ? std::sqrt(std::max(0.0, hi)) : 0.0;
      plane.controllable[i] = std::sqrt(std::max(0.0, high[i]));
    }
  }
  out.timing = std::make_shared<const TabulatedTiming>(std::move(s), std::move(sdot));
  out.duration = out.timing->duration();
  return out;
}

}  // namespace posturelab
