// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/dynamics/forward_dynamics.hpp"

#include <cassert>
#include "posturelab/core/batch_sin_cos.hpp"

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
  // Pass 3's coefficients per link, written by pass 2 (see pass 3).
  double* k0 = ws.accelerationFree.data();
  double* kX = ws.accelerationGainX.data();
  double* kY = ws.accelerationGainY.data();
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
  //
  // The division 1/D is the loop's critical path (each D needs the child's I^a, which needs
  // the child's 1/D). So everything that does not need 1/D is formed while it is in flight:
  // with R the rotation by q_i, the (x, y) block transported to frame i−1 is
  //   R (I^A_xy − U_xy U_xyᵀ / D) Rᵀ = P − g gᵀ / D,  P = R I^A_xy Rᵀ,  g = R U_xy,
  // and the bias force likewise: R p^a_xy = R (p^A + I^A c)_xy + g (u − U_xyᵀ c) / D.
  // After the division, three multiply-subtracts give the next link's inertia.
  double aWW = 0.0, aWX = 0.0, aWY = 0.0, aXX = 0.0, aXY = 0.0, aYY = 0.0;
  double aN = 0.0, aX = 0.0, aY = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    const double m = mass[i];
    const double mc = moment[i];
    const double D = jointInertia[i] + aWW;
    const double iWX = aWX;
    const double iWY = mc + aWY;
    const double iXX = m + aXX;
    const double iXY = aXY;
    const double iYY = m + aYY;
    const double bN = pN[i] + aN;
    const double ui = tau[i] - friction[i] * qd[i] - bN;
    const double inverseD = 1.0 / D;
    // g = R U_xy and e = u − U_xyᵀ c, c = (0, cX, cY): free of 1/D.
    const double c = cq[i], s = sq[i];
    const double gX = c * iWX - s * iWY;
    const double gY = s * iWX + c * iWY;
    const double e = ui - iWX * cX[i] - iWY * cY[i];
    // Pass 3's coefficients of this link (see there): k0 = e/D, (kX, kY) = g/D.
    const double ratio = e * inverseD;
    k0[i] = ratio;
    kX[i] = gX * inverseD;
    kY[i] = gY * inverseD;
    if (i == 0) break;
    // Transform to frame i−1: rotate by +q_i, then shift the origin by L_{i−1} along x.
    const double L = length[i - 1];
    const double cc = c * c, ss = s * s, cs = c * s;
    // P = R I^A_xy Rᵀ: free of 1/D.
    const double pXX = cc * iXX - 2.0 * cs * iXY + ss * iYY;
    const double pXY = cs * (iXX - iYY) + (cc - ss) * iXY;
    const double pYY = ss * iXX + 2.0 * cs * iXY + cc * iYY;
    // R (p^A + I^A c)_xy: free of 1/D too.
    const double hX = pX[i] + aX + iXX * cX[i] + iXY * cY[i];
    const double hY = pY[i] + aY + iXY * cX[i] + iYY * cY[i];
    const double fX = c * hX - s * hY;
    const double fY = s * hX + c * hY;
    // B = P − g gᵀ / D, the transported bias force f + g e / D (its ω part: n + u = τ − b q̇).
    const double bXX = pXX - gX * kX[i];
    const double bXY = pXY - gX * kY[i];
    const double bYY = pYY - gY * kY[i];
    const double fx = fX + gX * ratio;
    const double fy = fY + gY * ratio;
    aWW = L * L * bYY;
    aWX = L * bXY;
    aWY = L * bYY;
    aXX = bXX;
    aXY = bXY;
    aYY = bYY;
    aN = bN + ui + L * fy;
    aX = fx;
    aY = fy;
  }

  // Pass 3, base to tip: a'_i = X_i a_{i−1} + c_i, q̈_i = (u_i − Uᵢᵀ a'_i)/D_i, a_i = a'_i + S q̈_i.
  // With a_{i−1} = (W, X, Y), a'_i = (W, R_iᵀ (X, Y + L_{i−1} W) + c_i), and Uᵢᵀ a'_i expanded with
  // pass 2's k0 = (u − U_xyᵀ c)/D and (kX, kY) = R_i U_xy / D (D/D = 1 for the W term):
  //   q̈_i = (k0 − kX X − kY Y) − (1 + L_{i−1} kY) W.
  // The bracket needs only the parent's (X, Y), so the chain from W to the next W is one
  // multiply-subtract and an add. (Forming the link's absolute α_i = W + q̈_i instead and
  // differencing it made RNEA(ABA(τ)) − τ 80 times larger at n = 100: keep the form above.)
  double accW = 0.0, accX = 0.0, accY = model.gravity();
  shift = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = cq[i], s = sq[i];
    const double ayShifted = accY + shift * accW;
    const double acc = (k0[i] - kX[i] * accX - kY[i] * accY) - (1.0 + shift * kY[i]) * accW;
    const double axNew = c * accX + s * ayShifted + cX[i];
    const double ayNew = -s * accX + c * ayShifted + cY[i];
    qdd[i] = acc;
    accW += acc;
    accX = axNew;
    accY = ayNew;
    shift = length[i];
  }
}

}  // namespace posturelab
