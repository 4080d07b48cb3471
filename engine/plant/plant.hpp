// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What the controller drives: a plant holds the arm's state (q, q̇) and advances it by one
/// control step under a torque held over that step. The rigid plant (engine/plant/rigid_plant.hpp)
/// integrates the exact dynamics; a Box2D plant implements the same interface.

#include <span>
#include <string_view>

#include <Eigen/Core>

#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/plant/contact.hpp"

namespace posturelab {

/// An arm that can be reset and stepped. Implementations allocate nothing in step().
class Plant {
 public:
  virtual ~Plant() = default;

  /// Number of joints n.
  virtual int links() const = 0;
  /// Which kind of plant this is.
  virtual PlantType type() const = 0;
  /// The scene file's name of the kind, for reports ("rigid", "box2d").
  std::string_view name() const { return toString(type()); }
  /// Puts the arm at joint angles q0 [rad] (relative) with velocities qd0 [rad/s], size n.
  virtual void reset(const Eigen::Ref<const Eigen::VectorXd>& q0,
                     const Eigen::Ref<const Eigen::VectorXd>& qd0) = 0;
  /// Advances the state by one control step of dt [s] with the joint torques tau [N·m] (size n)
  /// held constant over the whole step (the plant may take several inner steps).
  virtual void step(const Eigen::Ref<const Eigen::VectorXd>& tau, double dt) = 0;
  /// Current joint angles [rad], size n.
  virtual const Eigen::VectorXd& q() const = 0;
  /// Current joint velocities [rad/s], size n.
  virtual const Eigen::VectorXd& qd() const = 0;
  /// Whether the plant's own solver keeps links out of obstacles and reports the contacts that
  /// do it (Box2D). A plant that lets links pass through obstacles (rigid) returns false; its
  /// contacts are overlaps a CollisionMonitor finds.
  virtual bool reportsContacts() const { return false; }
  /// The arm–obstacle contacts that acted during the last step() (normal force > 0), world
  /// frame; empty after reset() and on plants that do not report contacts. Valid until the
  /// next step() or reset().
  virtual std::span<const ContactPoint> contacts() const { return {}; }
};

}  // namespace posturelab
