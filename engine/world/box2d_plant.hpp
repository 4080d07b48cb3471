// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The arm as Box2D bodies: one dynamic body per link, revolute joints at the base (to a static
/// ground body) and between links, the scene's obstacles as static fixtures, real contacts (the
/// arm is stopped or deflected by an obstacle, links i and j ≥ i+2 collide with each other).
///
/// Each link's fixtures form the same capsule as the collision World's (a box of the link's
/// length and width w minus Box2D's 2·b2_polygonRadius skin, plus a disc of radius w/2 at each
/// joint). Obstacle discs are exact; obstacle polygons carry Box2D's skin b2_polygonRadius
/// (1 cm in Box2D units, 1 mm of the real scene at the default scale 10). Mass, centre of mass
/// and inertia are set from the ArmModel (not from fixture density).
///
/// Length scale. Box2D is tuned for moving bodies of 0.1–10 units (its slop b2_linearSlop =
/// 5 mm and skin are absolute), the paper's links are 8 cm: the Box2D world is the real one
/// with every length multiplied by s (default 10), time and masses unchanged. Then, for every
/// link, I' = m·(s·r)² = s²·I (all inertias), angles and angular rates are unchanged, linear
/// positions, velocities and accelerations scale by s, forces by s (f = m·a), and torques by
/// s² (τ = I·θ̈, or τ = r × f = s·r × s·f): the plant applies τ' = s²·τ and gravity s·g, and
/// reads angles and rates back unchanged.
///
/// Torques: the controller's joint torque τ_i acts as +s²τ_i on link i and −s²τ_i on link i−1
/// (on the ground for i = 1), plus the viscous joint friction −b_i·q̇_i of the model. Joint
/// angles are relative: q_1 = θ_1, q_i = θ_i − θ_{i−1}; rates likewise from the bodies'
/// angular velocities.
///
/// Stepping: each step(τ, dt) takes `substeps` Box2D steps of dt/substeps with τ held
/// (semi-implicit Euler with sequential-impulse joints); the velocity and position iteration
/// counts and warm starting are settable. Box2D works in single precision.
///
/// Contacts (contacts()): after the last Box2D step of a step(), every touching arm–obstacle
/// manifold point whose normal impulse p' is positive, read from Box2D's contact list. Box2D's
/// impulse is in its units, p' = s·p [N·s] (velocities scale by s); over a Box2D step of h it
/// is the normal force F = p'/(s·h) [N]. Points are Box2D's world manifold points (÷ s, plus
/// the base), the normal points from the obstacle into the link. Self-contacts (link–link) are
/// internal forces of the arm and are not reported.

#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/obstacle.hpp"
#include "posturelab/plant/plant.hpp"
#include "posturelab/core/result.hpp"

namespace posturelab {

struct Scene;

/// Settings of the Box2D plant, chosen from the fidelity measurement of tests/test_box2d_plant.cpp
/// (paper scene, same torques into this plant and the exact rigid one):
/// - the controller must run at the Box2D step rate, ≈ 1 ms: with dt = 1 ms and one Box2D step
///   per control step, feedforward tracks to ≈ 2e-5 rad (rigid plant: the same) and PD to 0.13 rad;
///   at the paper's 5 ms this semi-implicit plant is at or past the PD loop's stability edge
///   (posture errors ≈ 1 rad for every controller and iteration count), and holding a 5 ms
///   torque over 5–10 Box2D substeps still leaves 0.1–0.25 rad (the zero-order hold itself);
/// - 8 velocity / 3 position iterations (Box2D's defaults) track as well as 30 or 100 with
///   warm starting on, at half the cost (≈ 10 µs against ≈ 22 µs a step, n = 10);
/// - scale 10 against 1: the same tracking, joints 5× tighter, half the cost.
struct Box2dPlantOptions {
  double lengthScale = 10.0;    ///< Box2D units per metre, s > 0 (see @file)
  int velocityIterations = 8;   ///< Box2D velocity iterations per step ≥ 1 (Box2D's default)
  int positionIterations = 3;   ///< Box2D position iterations per step ≥ 0 (Box2D's default)
  int substeps = 1;             ///< Box2D steps per control step, torque held, ≥ 1
  bool warmStarting = true;     ///< Box2D's warm starting of joint and contact impulses
  bool selfCollision = true;    ///< links i, j ≥ i+2 collide with each other
};

/// The Box2D arm; see this file's description. Not copyable; reset() rebuilds the Box2D world, step() does not allocate
/// (beyond what Box2D's own block allocator does when a new contact appears).
class Box2dPlant final : public Plant {
 public:
  /// @param model the simulated arm; @param obstacles static obstacles; @param base joint 1 [m];
  /// @param linkWidth w [m] > 0; @param options the solver's iterations and scale
  /// (Box2dPlantOptions). Fails on a bad obstacle or option, naming it.
  static Result<std::unique_ptr<Box2dPlant>> create(const ArmModel& model, const std::vector<Obstacle>& obstacles,
                                                    const Eigen::Vector2d& base, double linkWidth,
                                                    const Box2dPlantOptions& options = {});
  ~Box2dPlant() override;
  Box2dPlant(const Box2dPlant&) = delete;
  Box2dPlant& operator=(const Box2dPlant&) = delete;

  int links() const override;
  PlantType type() const override { return PlantType::Box2d; }
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& qd0) override;
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau, double dt) override;
  const Eigen::VectorXd& q() const override;
  const Eigen::VectorXd& qd() const override;
  bool reportsContacts() const override { return true; }
  std::span<const ContactPoint> contacts() const override;

  const Box2dPlantOptions& options() const;
  /// Largest distance [m] between the two bodies' anchor points of any joint, now (0 for a
  /// perfectly held chain): how far Box2D's iterative solver lets the joints come apart.
  double maxJointGap() const;
  /// Number of arm–obstacle contact points Box2D holds now (touching manifolds).
  int obstacleContacts() const;

 private:
  struct Impl;
  explicit Box2dPlant(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The scene's Box2D plant: Scene::plantArmModel(), its obstacles, arm.base, arm.width (default
/// L_1/4); `options.substeps` is taken from the scene's simulation.substeps when `useSceneSubsteps`.
Result<std::unique_ptr<Plant>> makeBox2dPlant(const Scene& scene, const Box2dPlantOptions& options = {},
                                              bool useSceneSubsteps = true);

}  // namespace posturelab
