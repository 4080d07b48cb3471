// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/dynamics/bias_forces.hpp"

#include <cassert>

#include "posturelab/dynamics/detail/newton_euler_pass.hpp"

namespace posturelab {

void biasForces(const ArmModel& model, DynamicsWorkspace& workspace,
                const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> h) {
  assert(q.size() == model.links() && qd.size() == model.links() && h.size() == model.links());
  // h = RNEA(q, q̇, 0).
  detail::newtonEulerPass(model, workspace, q.data(), qd.data(), nullptr, h.data());
}

}  // namespace posturelab
