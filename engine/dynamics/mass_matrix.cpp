// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/dynamics/mass_matrix.hpp"

#include <cassert>
#include "posturelab/core/batch_sin_cos.hpp"

namespace posturelab {

void massMatrix(const ArmModel& model, DynamicsWorkspace& ws,
                const Eigen::Ref<const Eigen::VectorXd>& qRef, Eigen::Ref<Eigen::MatrixXd> M) {
  const int n = model.links();
  assert(ws.links() == n && qRef.size() == n && M.rows() == n && M.cols() == n);
  const double* q = qRef.data();
  const double* length = model.lengths().data();
  const double* mass = model.masses().data();
  const double* moment = model.firstMoments().data();
  const double* jointInertia = model.jointInertias().data();
  double* cq = ws.cosQ.data();
  double* sq = ws.sinQ.data();
  double* cWW = ws.inertiaWW.data();
  double* cWX = ws.inertiaWX.data();
  double* cWY = ws.inertiaWY.data();

  batchSinCos(q, n, sq, cq);
  // Composite inertias, tip to base: I^C_i = I_i + X_{i+1}ᵀ I^C_{i+1} X_{i+1}; only the
  // ω column I^C_i S is kept per link, the full matrix is carried.
  double aWW = 0.0, aWX = 0.0, aWY = 0.0, aXX = 0.0, aXY = 0.0, aYY = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    const double iWW = jointInertia[i] + aWW;
    const double iWX = aWX;
    const double iWY = moment[i] + aWY;
    const double iXX = mass[i] + aXX;
    const double iXY = aXY;
    const double iYY = mass[i] + aYY;
    cWW[i] = iWW;
    cWX[i] = iWX;
    cWY[i] = iWY;
    if (i == 0) break;
    // B = R̂ I R̂ᵀ (rotate by +q_i), then Pᵀ B P (shift by L_{i−1}).
    const double c = cq[i], s = sq[i];
    const double L = length[i - 1];
    const double cc = c * c, ss = s * s, cs = c * s;
    const double bWX = c * iWX - s * iWY;
    const double bWY = s * iWX + c * iWY;
    const double bXX = cc * iXX - 2.0 * cs * iXY + ss * iYY;
    const double bXY = cs * (iXX - iYY) + (cc - ss) * iXY;
    const double bYY = ss * iXX + 2.0 * cs * iXY + cc * iYY;
    aWW = iWW + 2.0 * L * bWY + L * L * bYY;
    aWX = bWX + L * bXY;
    aWY = bWY + L * bYY;
    aXX = bXX;
    aXY = bXY;
    aYY = bYY;
  }
  // M_ii = Sᵀ I^C_i S; F = I^C_i S carried to each ancestor j: M_ji = Sᵀ F.
  for (int i = 0; i < n; ++i) {
    double fN = cWW[i], fX = cWX[i], fY = cWY[i];
    M(i, i) = fN;
    for (int j = i; j > 0; --j) {
      const double c = cq[j], s = sq[j];
      const double parentX = c * fX - s * fY;
      const double parentY = s * fX + c * fY;
      fN += length[j - 1] * parentY;
      fX = parentX;
      fY = parentY;
      M(j - 1, i) = fN;
      M(i, j - 1) = fN;
    }
  }
}

}  // namespace posturelab
