// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/plant/integrator.hpp"

#include <cassert>

namespace posturelab {

IntegratorWorkspace::IntegratorWorkspace(int size)
    : qdd(Eigen::VectorXd::Zero(size)),
      stageQ(Eigen::VectorXd::Zero(size)),
      stageQd(Eigen::VectorXd::Zero(size)),
      sumQ(Eigen::VectorXd::Zero(size)),
      sumQd(Eigen::VectorXd::Zero(size)) {}

void integrateStep(IntegratorType type, SecondOrderSystem& system, Eigen::Ref<Eigen::VectorXd> q,
                   Eigen::Ref<Eigen::VectorXd> qd, double dt, IntegratorWorkspace& ws) {
  assert(ws.size() == q.size() && q.size() == qd.size());
  switch (type) {
    case IntegratorType::Euler:
      // q⁺ = q + dt·q̇, q̇⁺ = q̇ + dt·q̈(q, q̇): both from the state at the start.
      system.acceleration(q, qd, ws.qdd);
      q += dt * qd;
      qd += dt * ws.qdd;
      return;
    case IntegratorType::SemiImplicitEuler:
      // q̇⁺ = q̇ + dt·q̈(q, q̇), then q⁺ = q + dt·q̇⁺.
      system.acceleration(q, qd, ws.qdd);
      qd += dt * ws.qdd;
      q += dt * qd;
      return;
    case IntegratorType::Rk4: {
      // x = (q, q̇), ẋ = (q̇, f): k1 at x, k2 at x + dt/2·k1, k3 at x + dt/2·k2, k4 at x + dt·k3;
      // x⁺ = x + dt/6·(k1 + 2k2 + 2k3 + k4). The q-slope of stage j is the q̇ of stage j.
      const double half = 0.5 * dt;
      // k1
      system.acceleration(q, qd, ws.qdd);
      ws.sumQ = qd;
      ws.sumQd = ws.qdd;
      // k2
      ws.stageQ = q + half * qd;
      ws.stageQd = qd + half * ws.qdd;
      system.acceleration(ws.stageQ, ws.stageQd, ws.qdd);
      ws.sumQ += 2.0 * ws.stageQd;
      ws.sumQd += 2.0 * ws.qdd;
      // k3
      ws.stageQ = q + half * ws.stageQd;
      ws.stageQd = qd + half * ws.qdd;
      system.acceleration(ws.stageQ, ws.stageQd, ws.qdd);
      ws.sumQ += 2.0 * ws.stageQd;
      ws.sumQd += 2.0 * ws.qdd;
      // k4
      ws.stageQ = q + dt * ws.stageQd;
      ws.stageQd = qd + dt * ws.qdd;
      system.acceleration(ws.stageQ, ws.stageQd, ws.qdd);
      ws.sumQ += ws.stageQd;
      ws.sumQd += ws.qdd;
      q += (dt / 6.0) * ws.sumQ;
      qd += (dt / 6.0) * ws.sumQd;
      return;
    }
  }
}

}  // namespace posturelab
