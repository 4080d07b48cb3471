// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/dynamics/inverse_dynamics.hpp"

#include <cassert>

#include "posturelab/core/batch_sin_cos.hpp"
#include "posturelab/dynamics/detail/newton_euler_pass.hpp"

namespace posturelab {
namespace detail {

void newtonEulerPass(const ArmModel& model, DynamicsWorkspace& ws, const double* q,
                     const double* qd, const double* qdd, double* tau) {
  const int n = model.links();
  assert(ws.links() == n);
  const double* length = model.lengths().data();
  const double* mass = model.masses().data();
  const double* moment = model.firstMoments().data();
  const double* jointInertia = model.jointInertias().data();
  const double* friction = model.frictions().data();
  double* cq = ws.cosQ.data();
  double* sq = ws.sinQ.data();
  double* fN = ws.forceN.data();
  double* fX = ws.forceX.data();
  double* fY = ws.forceY.data();
  batchSinCos(q, n, sq, cq);

  // Base: v_0 = 0; a_0 = −gravity = (0, 0, g), so gravity acts on every link.
  double w = 0.0, vx = 0.0, vy = 0.0;
  double aw = 0.0, ax = 0.0, ay = model.gravity();
  double shift = 0.0;  // L_{i−1}: joint i lies at x = L_{i−1} in frame i−1 (joint 1 at the base)
  for (int i = 0; i < n; ++i) {
    const double c = cq[i], s = sq[i];
    const double rate = qd[i];
    const double jointAcc = qdd ? qdd[i] : 0.0;
    // v_i = X_i v_{i−1} + S q̇_i: shift to joint i (vy += L ω), rotate by −q_i.
    const double vyShifted = vy + shift * w;
    const double ayShifted = ay + shift * aw;
    const double vxNew = c * vx + s * vyShifted;
    const double vyNew = -s * vx + c * vyShifted;
    // a_i = X_i a_{i−1} + S q̈_i + v_i × S q̇_i, with v × S q̇ = (0, vy q̇, −vx q̇).
    const double axNew = c * ax + s * ayShifted + vyNew * rate;
    const double ayNew = -s * ax + c * ayShifted - vxNew * rate;
    w += rate;
    aw += jointAcc;
    vx = vxNew;
    vy = vyNew;
    ax = axNew;
    ay = ayNew;
    // f_i = I_i a_i + v_i ×* I_i v_i with I_i = [[I_o, 0, mc], [0, m, 0], [mc, 0, m]]:
    // n = I_o α + mc (ay + ω vx), fx = m (ax − ω vy) − mc ω², fy = m (ay + ω vx) + mc α.
    const double m = mass[i];
    const double mc = moment[i];
    fN[i] = jointInertia[i] * aw + mc * (ay + w * vx);
    fX[i] = m * (ax - w * vy) - mc * w * w;
    fY[i] = m * (ay + w * vx) + mc * aw;
    shift = length[i];
  }
  // Tip to base: τ_i = S_iᵀ F_i + b_i q̇_i, F_{i−1} = f_{i−1} + X_iᵀ F_i.
  double totalN = 0.0, totalX = 0.0, totalY = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    totalN += fN[i];
    totalX += fX[i];
    totalY += fY[i];
    tau[i] = totalN + friction[i] * qd[i];
    if (i == 0) break;
    // X_iᵀ: rotate by +q_i, then n += L_{i−1} fy (moment about joint i−1).
    const double c = cq[i], s = sq[i];
    const double parentX = c * totalX - s * totalY;
    const double parentY = s * totalX + c * totalY;
    totalN += length[i - 1] * parentY;
    totalX = parentX;
    totalY = parentY;
  }
}

}  // namespace detail

void inverseDynamics(const ArmModel& model, DynamicsWorkspace& workspace,
                     const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd,
                     const Eigen::Ref<const Eigen::VectorXd>& qdd, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.links() && qd.size() == model.links() && qdd.size() == model.links() &&
         tau.size() == model.links());
  detail::newtonEulerPass(model, workspace, q.data(), qd.data(), qdd.data(), tau.data());
}

}  // namespace posturelab
