// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The two step loops the benchmarks compare: one PostureLab control step (RNEA feedforward,
/// the feedforward law, ABA, explicit Euler) and MuJoCo's mj_step on the same chain
/// (engine/model/arm_model.hpp → tests/support/mujoco_chain.hpp), both restarted after one
/// paper run of steps so that the timing stays that of sane states.

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <Eigen/Core>

#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/forward_dynamics.hpp"
#include "posturelab/dynamics/inverse_dynamics.hpp"
#include "posturelab/model/arm_model.hpp"
#include "support/mujoco_chain.hpp"

namespace posturelab::bench {

inline constexpr double kDt = 0.005;       ///< the paper's step [s]
inline constexpr int kStepsPerRun = 1600;  ///< the paper's run: 8 s at 5 ms

/// The paper's link (0.08 m, 0.3 kg, uniform beam), n of them.
inline ArmModel paperArm(int n) { return *ArmModel::uniform(n, 0.08, 0.3, 0.0); }

/// A smooth bent posture, its rate and acceleration: what a tracking step sees.
struct BentPosture {
  Eigen::VectorXd q, qd, qdd;
  explicit BentPosture(int n) : q(n), qd(n), qdd(n) {
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) / n;
      q[i] = 0.6 * std::sin(2.0 * M_PI * s) / n + (i == 0 ? 0.3 : 0.0);
      qd[i] = 0.2 * std::cos(2.0 * M_PI * s) / n;
      qdd[i] = 0.1 * std::sin(4.0 * M_PI * s) / n;
    }
  }
};

/// One control step as the simulation does it: τ_ff = RNEA(q_d, q̇_d, q̈_d),
/// τ = τ_ff + Kv (q̇_d − q̇) + Kp (q_d − q), q̈ = ABA(q, q̇, τ), explicit Euler.
struct ControlLoop {
  ArmModel model;
  DynamicsWorkspace ws;
  BentPosture desired;
  Eigen::VectorXd q, qd, qdd, tauFF, tau;
  double kp, kv;
  int step = 0;
  explicit ControlLoop(const ArmModel& arm, double kp = 4.0, double kv = 0.02)
      : model(arm), ws(model), desired(arm.links()), q(desired.q), qd(desired.qd), qdd(arm.links()),
        tauFF(arm.links()), tau(arm.links()), kp(kp), kv(kv) {}
  void run() {
    inverseDynamics(model, ws, desired.q, desired.qd, desired.qdd, tauFF);
    tau = tauFF + kv * (desired.qd - qd) + kp * (desired.q - q);
    forwardDynamics(model, ws, q, qd, tau, qdd);
    q += kDt * qd;    // q_{k+1} = q_k + dt q̇_k
    qd += kDt * qdd;  // q̇_{k+1} = q̇_k + dt q̈_k
    // Restart after one paper run, or when the loop leaves its stability region (explicit
    // Euler with the paper's gains diverges for long arms).
    if (++step == kStepsPerRun || !(std::abs(q[q.size() - 1]) < 10.0)) {
      step = 0;
      q = desired.q;
      qd = desired.qd;
    }
  }
};

/// MuJoCo's chain under a constant joint torque, Euler at the same step. The torque on joint i
/// is 1e-3·cos(i) N·m scaled by m_i·L_i² relative to the paper's link, so that every chain
/// moves about as gently as the paper's arm does.
struct MujocoLoop {
  std::unique_ptr<testing::MujocoChain> chain;
  BentPosture start;
  int step = 0;
  explicit MujocoLoop(const ArmModel& arm)
      : chain(testing::makeMujocoChain(arm, kDt, "Euler")), start(arm.links()) {
    if (!chain->model) throw std::runtime_error(chain->error);
    reset();
    const double paperLink = 0.3 * 0.08 * 0.08;  // m·L² of the paper's link [kg·m²]
    for (int i = 0; i < arm.links(); ++i) {
      const double link = arm.masses()[i] * arm.lengths()[i] * arm.lengths()[i];
      chain->data->qfrc_applied[i] = 1e-3 * std::cos(i) * link / paperLink;
    }
  }
  void reset() {
    const auto n = static_cast<std::size_t>(chain->model->nv);
    std::memcpy(chain->data->qpos, start.q.data(), sizeof(double) * n);
    std::memcpy(chain->data->qvel, start.qd.data(), sizeof(double) * n);
  }
  void run() {
    mj_step(chain->model, chain->data);
    if (++step == kStepsPerRun) {
      step = 0;
      reset();
    }
  }
};

}  // namespace posturelab::bench
