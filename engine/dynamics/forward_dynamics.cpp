// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/dynamics/forward_dynamics.hpp"

#include <cassert>
#include "engine/core/batch_sin_cos.hpp"

namespace posturelab {

void forwardDynamics(const ArmModel& model, DynamicsWorkspace& ws,
                     const Eigen::Ref<const Eigen::VectorXd>& qRef,
                     const Eigen::Ref<const Eigen::VectorXd>& qdRef,
                     const Eigen::Ref<const Eigen::VectorXd>& tauRef, Eigen::Ref<Eigen::VectorXd> qddRef) {
  const int n = model.links();
  assert(ws.links() == n && qRef.size() == n && qdRef.size() == n && tauRef.size() == n &&
         qddRef.size() == n);
  const double* q = qRef.data();
  const double* qd = qdRef.data();
  const double* tau = tauRef.data();
  double* qdd = qddRef.data();
  const double* length = model.lengths().data();
  const double* mass = model.masses().data();
  const double* moment = model.firstMoments().data();
  const double* jointInertia = model.jointInertias().data();
  const double* friction = model.frictions().data();
  double* cq = ws.cosQ.data();
  double* sq = ws.sinQ.data();
  double* cX = ws.biasAccX.data();
  double* cY = ws.biasAccY.data();
  double* pN = ws.forceN.data();
  double* pX = ws.forceX.data();
  double* pY = ws.forceY.data();
  double* uW = ws.inertiaWW.data();  // U_i = I^A_i S: (D_i, U_x, U_y)
  double* uX = ws.inertiaWX.data();
  double* uY = ws.inertiaWY.data();
  double* u = ws.jointForce.data();
  double* invD = ws.inverseJointInertia.data();
  batchSinCos(q, n, sq, cq);

  // Pass 1, base to tip: v_i = X_i v_{i−1} + S q̇_i, c_i = v_i × S q̇_i = (0, vy q̇, −vx q̇),
  // p_i = v_i ×* I_i v_i = (mc ω vx, −ω (mc ω + m vy), m ω vx).
  double w = 0.0, vx = 0.0, vy = 0.0;
  double shift = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = cq[i], s = sq[i];
    const double vyShifted = vy + shift * w;
    const double vxNew = c * vx + s * vyShifted;
    const double vyNew = -s * vx + c * vyShifted;
    vx = vxNew;
    vy = vyNew;
    w += qd[i];
    cX[i] = vy * qd[i];
    cY[i] = -vx * qd[i];
    const double m = mass[i];
    const double mc = moment[i];
    pN[i] = mc * w * vx;
    pX[i] = -w * (mc * w + m * vy);
    pY[i] = m * w * vx;
    shift = length[i];
  }

  // Pass 2, tip to base: I^A_i = I_i + X_{i+1}ᵀ I^a_{i+1} X_{i+1}, p^A_i likewise, with
  // I^a = I^A − U Uᵀ/D, p^a = p^A + I^a c + U u/D, U = I^A S, D = Sᵀ U, u = τ − b q̇ − Sᵀ p^A.
  // The child's contribution (aWW … aYY, aN, aX, aY) is carried in frame i.
  double aWW = 0.0, aWX = 0.0, aWY = 0.0, aXX = 0.0, aXY = 0.0, aYY = 0.0;
  double aN = 0.0, aX = 0.0, aY = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    const double m = mass[i];
    const double mc = moment[i];
    const double iWW = jointInertia[i] + aWW;
    const double iWX = aWX;
    const double iWY = mc + aWY;
    const double iXX = m + aXX;
    const double iXY = aXY;
    const double iYY = m + aYY;
    const double bN = pN[i] + aN;
    const double bX = pX[i] + aX;
    const double bY = pY[i] + aY;
    const double D = iWW;
    const double ui = tau[i] - friction[i] * qd[i] - bN;
    uW[i] = D;
    uX[i] = iWX;
    uY[i] = iWY;
    u[i] = ui;
    const double inverseD = 1.0 / D;
    invD[i] = inverseD;
    if (i == 0) break;
    // I^a = I^A − U Uᵀ / D (its ω row and column vanish: I^a S = 0).
    const double xx = iXX - iWX * iWX * inverseD;
    const double xy = iXY - iWX * iWY * inverseD;
    const double yy = iYY - iWY * iWY * inverseD;
    // p^a = p^A + I^a c + U u / D, c = (0, cX, cY).
    const double ratio = ui * inverseD;
    const double qN = bN + D * ratio;  // the ω part of I^a c is zero
    const double qX = bX + xx * cX[i] + xy * cY[i] + iWX * ratio;
    const double qY = bY + xy * cX[i] + yy * cY[i] + iWY * ratio;
    // Transform to frame i−1: rotate by +q_i (B = R̂ A R̂ᵀ), shift by L_{i−1} (Pᵀ B P).
    // The 2×2 block rotates as mean ½(xx + yy) fixed, deviator (½(xx − yy), xy) by 2 q_i.
    const double c = cq[i], s = sq[i];
    const double L = length[i - 1];
    const double cos2 = c * c - s * s, sin2 = 2.0 * c * s;
    const double mean = 0.5 * (xx + yy), deviator = 0.5 * (xx - yy);
    const double rotated = cos2 * deviator - sin2 * xy;
    const double bXX = mean + rotated;
    const double bXY = sin2 * deviator + cos2 * xy;
    const double bYY = mean - rotated;
    aWW = L * L * bYY;
    aWX = L * bXY;
    aWY = L * bYY;
    aXX = bXX;
    aXY = bXY;
    aYY = bYY;
    const double fx = c * qX - s * qY;
    const double fy = s * qX + c * qY;
    aN = qN + L * fy;
    aX = fx;
    aY = fy;
  }

  // Pass 3, base to tip: a'_i = X_i a_{i−1} + c_i, q̈_i = (u_i − Uᵢᵀ a'_i)/D_i, a_i = a'_i + S q̈_i.
  double accW = 0.0, accX = 0.0, accY = model.gravity();
  shift = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = cq[i], s = sq[i];
    const double ayShifted = accY + shift * accW;
    const double axNew = c * accX + s * ayShifted + cX[i];
    const double ayNew = -s * accX + c * ayShifted + cY[i];
    const double acc = (u[i] - uW[i] * accW - uX[i] * axNew - uY[i] * ayNew) * invD[i];
    qdd[i] = acc;
    accW += acc;
    accX = axNew;
    accY = ayNew;
    shift = length[i];
  }
}

}  // namespace posturelab
