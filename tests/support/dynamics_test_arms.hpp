// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the dynamics tests: random non-uniform arms, the closed-form pendulum, a
/// scene of an arm, and random states. Header-only.

#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/scene.hpp"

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

/// The one-link pendulum of the closed-form tests: L = 0.5 m, m = 2 kg, centre of mass at
/// c = 0.2 m, I = 0.03 kg·m² about it (I + m c² = 0.11 kg·m² about the joint), gravity 9.81 m/s²,
/// viscous friction `friction` [N·m·s/rad].
inline ArmModel pendulum(double friction) {
  ArmDefinition definition;
  definition.gravity = 9.81;
  definition.links.push_back(LinkDefinition{0.5, 2.0, 0.2, 0.03, friction});
  auto model = ArmModel::create(definition);
  if (!model) throw std::runtime_error(model.error());
  return *model;
}

/// The paper scene (Scene::paperDefaults, its obstacles kept) with `arm`'s links one by one
/// (lengths, masses, centres, inertias, friction) and its gravity, the base at
/// `base` [m].
inline Scene sceneWithArm(const ArmModel& arm, const Eigen::Vector2d& base) {
  Scene scene = Scene::paperDefaults();
  scene.arm.definition.links.clear();
  for (int i = 0; i < arm.links(); ++i) {
    LinkDefinition link;
    link.length = arm.lengths()[i];
    link.mass = arm.masses()[i];
    link.comOffset = arm.comOffsets()[i];
    link.inertia = arm.inertias()[i];
    link.friction = arm.frictions()[i];
    scene.arm.definition.links.push_back(link);
  }
  scene.arm.definition.gravity = arm.gravity();
  scene.arm.base = base;
  return scene;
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
