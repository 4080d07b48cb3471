// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/dynamics/dynamics_workspace.hpp"

namespace posturelab {

DynamicsWorkspace::DynamicsWorkspace(const ArmModel& model) {
  const auto n = static_cast<std::size_t>(model.links());
  for (std::vector<double>* buffer :
       {&cosQ, &sinQ, &velW, &velX, &velY, &accW, &accX, &accY, &biasAccX, &biasAccY, &forceN,
        &forceX, &forceY, &inertiaWW, &inertiaWX, &inertiaWY, &inertiaXX, &inertiaXY, &inertiaYY,
        &accelerationFree, &accelerationGainX, &accelerationGainY})
    buffer->assign(n, 0.0);
}

}  // namespace posturelab
