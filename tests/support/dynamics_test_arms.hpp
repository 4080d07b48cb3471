// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the dynamics tests: random non-uniform arms and random states. Header-only.

#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Core>

#include "engine/model/arm_model.hpp"

namespace posturelab::testing {

/// An arm of n links with lengths 0.04–0.15 m, masses 0.1–1 kg, centre of mass anywhere on
/// the link, inertia 0.3–3 × the uniform beam's, friction 0–`maxFriction` N·m·s/rad.
inline ArmModel randomArm(int n, double gravity, std::mt19937& rng, double maxFriction = 0.05) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ArmDefinition definition;
  definition.gravity = gravity;
  for (int i = 0; i < n; ++i) {
    LinkDefinition link;
    link.length = 0.04 + 0.11 * unit(rng);
    link.mass = 0.1 + 0.9 * unit(rng);
    link.comOffset = link.length * unit(rng);
    link.inertia = (0.3 + 2.7 * unit(rng)) * link.mass * link.length * link.length / 12.0;
    link.friction = maxFriction * unit(rng);
    definition.links.push_back(link);
  }
  auto model = ArmModel::create(definition);
  if (!model) throw std::runtime_error(model.error());
  return *model;
}

/// A vector of n values uniform in [−scale, scale].
inline Eigen::VectorXd randomVector(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = value(rng);
  return v;
}

/// ‖a − b‖∞ / max(‖b‖∞, floor): the relative error of a against the reference b.
inline double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor = 1e-12) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(b.lpNorm<Eigen::Infinity>(), floor);
}

}  // namespace posturelab::testing
