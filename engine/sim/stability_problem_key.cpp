// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/stability_problem_key.hpp"

namespace posturelab {
namespace {

bool sameVector(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a.size() == b.size() && a == b; }

bool sameModel(const ArmModel& a, const ArmModel& b) {
  return a.gravity() == b.gravity() && sameVector(a.lengths(), b.lengths()) && sameVector(a.masses(), b.masses()) &&
         sameVector(a.comOffsets(), b.comOffsets()) && sameVector(a.inertias(), b.inertias()) &&
         sameVector(a.frictions(), b.frictions());
}

}  // namespace

StabilityProblemKey::StabilityProblemKey(const StabilityProblem& p)
    : plant_(*p.plant), controller_(*p.controller), posture_(p.posture), velocity_(p.velocity),
      acceleration_(p.acceleration), kp_(p.kp), kv_(p.kv), type_(p.type), dt_(p.dt), integrator_(p.integrator),
      substeps_(p.substeps) {}

bool StabilityProblemKey::matches(const StabilityProblem& p) const {
  return type_ == p.type && dt_ == p.dt && integrator_ == p.integrator && substeps_ == p.substeps &&
         sameVector(posture_, p.posture) && sameVector(velocity_, p.velocity) &&
         sameVector(acceleration_, p.acceleration) && sameVector(kp_, p.kp) && sameVector(kv_, p.kv) &&
         sameModel(plant_, *p.plant) && sameModel(controller_, *p.controller);
}

}  // namespace posturelab
