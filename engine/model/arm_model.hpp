// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The immutable physical model of a planar serial arm: n rigid links joined by revolute
/// joints about z, the first joint at the base. Model / state / workspace are kept apart:
/// this is the model; the state is (q, q̇, t); buffers live in DynamicsWorkspace.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// What a user gives for one link; everything but length and mass has a default.
struct LinkDefinition {
  double length = 0.08;               ///< L_i [m] > 0
  double mass = 0.3;                  ///< m_i [kg] > 0
  std::optional<double> comOffset;    ///< centre of mass along the link from its joint [m]; default L_i/2
  std::optional<double> inertia;      ///< about the centre of mass [kg·m²] > 0; default m_i·L_i²/12
  double friction = 0.0;              ///< viscous joint friction b_i [N·m·s/rad] ≥ 0
  bool operator==(const LinkDefinition&) const = default;
};

/// What a user gives for a whole arm.
struct ArmDefinition {
  std::vector<LinkDefinition> links;  ///< base to tip, n ≥ 1
  double gravity = 0.0;               ///< acceleration of gravity along −y [m/s²] ≥ 0 (paper: 0)
  bool operator==(const ArmDefinition&) const = default;
};

/// The validated, immutable arm. All vectors have size n.
class ArmModel {
 public:
  /// Validates and builds; refuses non-positive or non-finite lengths, masses, inertias,
  /// a centre of mass outside [0, L_i], negative friction or gravity, with a message naming
  /// the link (1-based) and the field, e.g. "link 3: mass must be positive and finite (got -1)".
  static Result<ArmModel> create(const ArmDefinition& definition);
  /// n equal uniform-beam links of `length` [m] and `mass` [kg].
  static Result<ArmModel> uniform(int links, double length, double mass, double gravity = 0.0);

  int links() const { return static_cast<int>(length_.size()); }
  const Eigen::VectorXd& lengths() const { return length_; }     ///< L_i [m]
  const Eigen::VectorXd& masses() const { return mass_; }        ///< m_i [kg]
  const Eigen::VectorXd& comOffsets() const { return com_; }     ///< c_i [m] from joint i
  const Eigen::VectorXd& inertias() const { return inertia_; }   ///< I_i about the CoM [kg·m²]
  const Eigen::VectorXd& frictions() const { return friction_; } ///< b_i [N·m·s/rad]
  double gravity() const { return gravity_; }                    ///< g along −y [m/s²]
  double totalLength() const { return length_.sum(); }           ///< ℓ [m]
  /// I_i + m_i·c_i², inertia of link i about its joint [kg·m²] (derived, for the dynamics).
  const Eigen::VectorXd& jointInertias() const { return jointInertia_; }
  /// m_i·c_i, first moment of mass of link i about its joint [kg·m] (derived, for the dynamics).
  const Eigen::VectorXd& firstMoments() const { return firstMoment_; }

 private:
  ArmModel() = default;
  Eigen::VectorXd length_, mass_, com_, inertia_, friction_;
  Eigen::VectorXd jointInertia_, firstMoment_;
  double gravity_ = 0.0;
};

}  // namespace posturelab
