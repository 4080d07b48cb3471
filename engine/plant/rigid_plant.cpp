// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/plant/rigid_plant.hpp"

#include <algorithm>
#include <utility>

#include "posturelab/dynamics/forward_dynamics.hpp"

namespace posturelab {

RigidPlant::RigidPlant(ArmModel model, IntegratorType integrator, int substeps)
    : model_(std::move(model)),
      integrator_(integrator),
      substeps_(std::max(1, substeps)),
      dynamics_(model_),
      stepping_(model_.links()),
      q_(Eigen::VectorXd::Zero(model_.links())),
      qd_(Eigen::VectorXd::Zero(model_.links())),
      tau_(Eigen::VectorXd::Zero(model_.links())) {}

void RigidPlant::reset(const Eigen::Ref<const Eigen::VectorXd>& q0,
                       const Eigen::Ref<const Eigen::VectorXd>& qd0) {
  q_ = q0;
  qd_ = qd0;
}

void RigidPlant::step(const Eigen::Ref<const Eigen::VectorXd>& tau, double dt) {
  tau_ = tau;
  const double h = dt / substeps_;
  for (int j = 0; j < substeps_; ++j) integrateStep(integrator_, *this, q_, qd_, h, stepping_);
}

void RigidPlant::acceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd,
                              Eigen::Ref<Eigen::VectorXd> qdd) {
  // q̈ = M⁻¹(τ − c − g − b∘q̇), τ held over the control step.
  forwardDynamics(model_, dynamics_, q, qd, tau_, qdd);
}

Result<std::unique_ptr<Plant>> makeRigidPlant(const Scene& scene) {
  auto model = scene.plantArmModel();
  if (!model) return model.failure();
  return std::unique_ptr<Plant>(
      std::make_unique<RigidPlant>(std::move(model).value(), scene.simulation.integrator, scene.simulation.substeps));
}

}  // namespace posturelab
