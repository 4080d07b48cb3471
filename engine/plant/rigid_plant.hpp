// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The exact rigid-body plant: forward dynamics by the articulated-body algorithm of its own
/// ArmModel (which may differ from the controller's: heavier links, a tip payload, see
/// Scene::plantArmModel), integrated by explicit Euler, semi-implicit Euler or RK4.

#include <memory>

#include <Eigen/Core>

#include "posturelab/core/result.hpp"
#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/plant/integrator.hpp"
#include "posturelab/plant/plant.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// Rigid arm: q̈ = M(q)⁻¹(τ − c − g − b∘q̇) by ABA; each control step is `substeps` equal inner
/// integrator steps of dt/substeps with the torque held. Allocation-free after construction.
class RigidPlant final : public Plant, private SecondOrderSystem {
 public:
  /// @param model the simulated arm (copied); @param integrator how each inner step is taken;
  /// @param substeps inner steps per control step, ≥ 1 (values below 1 are taken as 1).
  RigidPlant(ArmModel model, IntegratorType integrator, int substeps = 1);

  int links() const override { return model_.links(); }
  PlantType type() const override { return PlantType::Rigid; }
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0,
             const Eigen::Ref<const Eigen::VectorXd>& qd0) override;
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau, double dt) override;
  const Eigen::VectorXd& q() const override { return q_; }
  const Eigen::VectorXd& qd() const override { return qd_; }

  const ArmModel& model() const { return model_; }
  IntegratorType integrator() const { return integrator_; }
  int substeps() const { return substeps_; }

 private:
  void acceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                    Eigen::Ref<Eigen::VectorXd> qdd) override;

  ArmModel model_;
  IntegratorType integrator_;
  int substeps_;
  DynamicsWorkspace dynamics_;
  IntegratorWorkspace stepping_;
  Eigen::VectorXd q_, qd_, tau_;
};

/// The scene's rigid plant: Scene::plantArmModel() under the scene's integrator and substeps;
/// fails as plantArmModel() does.
Result<std::unique_ptr<Plant>> makeRigidPlant(const Scene& scene);

}  // namespace posturelab
