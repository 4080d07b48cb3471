// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/control/posture_path.hpp"

#include <algorithm>
#include <cmath>

namespace posturelab {
namespace {

/// Chords shorter than this fraction of the whole path are merged into one knot.
constexpr double kMergeFraction = 1e-12;

}  // namespace

PosturePath::PosturePath(const std::vector<Posture>& waypoints, PathInterpolation interpolation)
    : interpolation_(interpolation) {
  if (waypoints.empty()) {
    points_.push_back(Posture::Zero());
  } else {
    // Cumulative chord length s_k = Σ ‖λ_j − λ_{j−1}‖, consecutive (near-)duplicates merged.
    double total = 0.0;
    for (std::size_t k = 1; k < waypoints.size(); ++k) total += (waypoints[k] - waypoints[k - 1]).norm();
    const double merge = kMergeFraction * total;
    points_.push_back(waypoints.front());
    std::vector<double> chord{0.0};
    for (std::size_t k = 1; k < waypoints.size(); ++k) {
      const double step = (waypoints[k] - points_.back()).norm();
      if (!(step > merge)) continue;
      chord.push_back(chord.back() + step);
      points_.push_back(waypoints[k]);
    }
    const double length = chord.back();
    knots_.reserve(chord.size());
    for (double s : chord) knots_.push_back(length > 0.0 ? s / length : 0.0);
    if (knots_.size() > 1) knots_.back() = 1.0;
  }
  if (knots_.empty()) knots_.push_back(0.0);

  const std::size_t m = points_.size();
  second_.assign(m, Posture::Zero());
  if (interpolation_ != PathInterpolation::CubicSpline || m < 3) return;
  // Natural spline moments M_k = η″(z_k), M_0 = M_last = 0; for k = 1 … m−2:
  //   h_{k−1}·M_{k−1} + 2(h_{k−1} + h_k)·M_k + h_k·M_{k+1} = 6·(d_k − d_{k−1}),
  // d_k = (λ_{k+1} − λ_k)/h_k. Tridiagonal, diagonally dominant: Thomas sweep.
  const std::size_t inner = m - 2;
  std::vector<double> upper(inner, 0.0);
  std::vector<Posture> rhs(inner, Posture::Zero());
  auto h = [&](std::size_t k) { return knots_[k + 1] - knots_[k]; };
  for (std::size_t r = 0; r < inner; ++r) {
    const std::size_t k = r + 1;
    const double lower = h(k - 1);
    const double diagonal = 2.0 * (h(k - 1) + h(k));
    const double up = h(k);
    const Posture b = 6.0 * ((points_[k + 1] - points_[k]) / h(k) - (points_[k] - points_[k - 1]) / h(k - 1));
    if (r == 0) {
      upper[r] = up / diagonal;
      rhs[r] = b / diagonal;
    } else {
      const double pivot = diagonal - lower * upper[r - 1];
      upper[r] = up / pivot;
      rhs[r] = (b - lower * rhs[r - 1]) / pivot;
    }
  }
  for (std::size_t r = inner; r-- > 0;) {
    second_[r + 1] = rhs[r];
    if (r + 1 < inner) second_[r + 1] -= upper[r] * second_[r + 2];
  }
}

std::size_t PosturePath::segmentOf(double z) const {
  // Segment k covers [z_k, z_{k+1}); the last one also z = 1.
  const auto above = std::upper_bound(knots_.begin(), knots_.end(), z);
  const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(above - knots_.begin() - 1, 0));
  return std::min(index, knots_.size() - 2);
}

PathPoint PosturePath::evaluate(double z) const {
  PathPoint point;
  if (points_.size() < 2) {
    point.eta = points_.front();
    return point;
  }
  const double zc = std::isnan(z) ? 0.0 : std::clamp(z, 0.0, 1.0);
  const std::size_t k = segmentOf(zc);
  const double h = knots_[k + 1] - knots_[k];
  const Posture& y0 = points_[k];
  const Posture& y1 = points_[k + 1];
  const double a = (knots_[k + 1] - zc) / h;  // weight of the left knot, 1 → 0
  const double b = (zc - knots_[k]) / h;      // weight of the right knot, 0 → 1
  if (interpolation_ == PathInterpolation::Linear) {
    point.eta = a * y0 + b * y1;
    point.deta = (y1 - y0) / h;
    return point;
  }
  const Posture& m0 = second_[k];
  const Posture& m1 = second_[k + 1];
  // S = a·y0 + b·y1 + h²/6·((a³ − a)·M0 + (b³ − b)·M1)
  // S′ = (y1 − y0)/h + h/6·((1 − 3a²)·M0 + (3b² − 1)·M1)
  // S″ = a·M0 + b·M1
  point.eta = a * y0 + b * y1 + (h * h / 6.0) * ((a * a * a - a) * m0 + (b * b * b - b) * m1);
  point.deta = (y1 - y0) / h + (h / 6.0) * ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1);
  point.ddeta = a * m0 + b * m1;
  return point;
}

Posture PosturePath::eta(double z) const { return evaluate(z).eta; }
Posture PosturePath::deta(double z) const { return evaluate(z).deta; }
Posture PosturePath::ddeta(double z) const { return evaluate(z).ddeta; }

}  // namespace posturelab
