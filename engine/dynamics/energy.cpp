// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/dynamics/energy.hpp"

#include <cassert>
#include <cmath>

#include "posturelab/core/batch_sin_cos.hpp"

namespace posturelab {

double kineticEnergy(const ArmModel& model, DynamicsWorkspace& ws,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd) {
  const int n = model.links();
  assert(ws.links() == n && q.size() == n && qd.size() == n);
  double* cq = ws.cosQ.data();
  double* sq = ws.sinQ.data();
  batchSinCos(q.data(), n, sq, cq);
  const double* length = model.lengths().data();
  const double* mass = model.masses().data();
  const double* moment = model.firstMoments().data();
  const double* jointInertia = model.jointInertias().data();
  // Link velocities in link frames as in RNEA; T = Σ ½ vᵢᵀ Iᵢ vᵢ
  // = Σ ½ (I_o ω² + 2 mc ω vy + m (vx² + vy²)).
  double w = 0.0, vx = 0.0, vy = 0.0;
  double shift = 0.0;
  double twice = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = cq[i], s = sq[i];
    const double vyShifted = vy + shift * w;
    const double vxNew = c * vx + s * vyShifted;
    const double vyNew = -s * vx + c * vyShifted;
    vx = vxNew;
    vy = vyNew;
    w += qd[i];
    twice += jointInertia[i] * w * w + 2.0 * moment[i] * w * vy + mass[i] * (vx * vx + vy * vy);
    shift = length[i];
  }
  return 0.5 * twice;
}

double potentialEnergy(const ArmModel& model, DynamicsWorkspace& ws,
                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int n = model.links();
  assert(ws.links() == n && q.size() == n);
  (void)ws;
  const double* length = model.lengths().data();
  const double* mass = model.masses().data();
  const double* moment = model.firstMoments().data();
  // V = g Σ m_i (y_i + c_i sin θ_i), θ_i = q_1 + … + q_i, y_i the height of joint i.
  double theta = 0.0, jointY = 0.0, sum = 0.0;
  for (int i = 0; i < n; ++i) {
    theta += q[i];
    const double s = std::sin(theta);
    sum += mass[i] * jointY + moment[i] * s;
    jointY += length[i] * s;
  }
  return model.gravity() * sum;
}

}  // namespace posturelab
