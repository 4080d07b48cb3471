// SPDX-License-Identifier: GPL-3.0-or-later
// The stability estimate: its one-step matrices against hand-formed ones, and its prediction
// against the simulation (ρ > 1 diverges, ρ < 1 does not).
#include <QtTest/QtTest>

#include <cmath>

#include <Eigen/LU>

#include "engine/dynamics/mass_matrix.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/sim/stability_estimate.hpp"

using namespace posturelab;

static QString statusName(RunStatus status) { return QString::fromUtf8(toString(status).data()); }

namespace {

constexpr double kMatrixTolerance = 1e-12;

StabilityProblem paperProblem(const ArmModel& model, const Eigen::VectorXd& q0, IntegratorType integrator) {
  StabilityProblem p;
  p.plant = &model;
  p.controller = &model;
  p.posture = q0;
  p.type = ControllerType::Pd;
  p.kp = Eigen::VectorXd::Constant(model.links(), 4.0);
  p.kv = Eigen::VectorXd::Constant(model.links(), 0.02);
  p.dt = 0.005;
  p.integrator = integrator;
  return p;
}

Eigen::VectorXd startPosture(const Scene& scene) {
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  DesiredState s(trajectory.links());
  trajectory.evaluate(0.0, s);
  return s.q;
}

}  // namespace

class TestStabilityEstimate : public QObject {
  Q_OBJECT

 private slots:
  void eulerMatrixIsIdentityPlusDtA() {
    const Scene scene = Scene::paperDefaults();
    const ArmModel model = *scene.armModel();
    const int n = model.links();
    const Eigen::VectorXd q0 = startPosture(scene);
    StabilityProblem p = paperProblem(model, q0, IntegratorType::Euler);
    DynamicsWorkspace ws(model);
    Eigen::MatrixXd M(n, n);
    massMatrix(model, ws, q0, M);
    const Eigen::MatrixXd Minv = M.inverse();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * p.kp.asDiagonal();
    A.bottomRightCorner(n, n) = -Minv * p.kv.asDiagonal();
    const Eigen::MatrixXd expected = Eigen::MatrixXd::Identity(2 * n, 2 * n) + p.dt * A;
    // Relative: dt·M⁻¹Kp reaches 1e3 for the lightest mode.
    QVERIFY((closedLoopStepMatrix(p) - expected).cwiseAbs().maxCoeff() <
            kMatrixTolerance * expected.cwiseAbs().maxCoeff());

    // Computed torque with an exact model: I + dt·[[0, I], [−Kp, −Kv]].
    p.type = ControllerType::ComputedTorque;
    Eigen::MatrixXd Act = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    Act.topRightCorner(n, n).setIdentity();
    Act.bottomLeftCorner(n, n) = -Eigen::MatrixXd(p.kp.asDiagonal());
    Act.bottomRightCorner(n, n) = -Eigen::MatrixXd(p.kv.asDiagonal());
    const Eigen::MatrixXd expectedCt = Eigen::MatrixXd::Identity(2 * n, 2 * n) + p.dt * Act;
    QVERIFY((closedLoopStepMatrix(p) - expectedCt).cwiseAbs().maxCoeff() < 1e-9);
  }

  void rk4WithHeldTorqueIsTheExactSampledLoop() {
    // One link without friction is a double integrator I·q̈ = τ, which RK4 integrates exactly
    // under a held τ = −kp q − kv q̇: Φ = [[1 − b/2, dt(1 − a/2)], [−b/dt, 1 − a]],
    // a = dt·kv/I, b = dt²·kp/I (I the joint inertia m L²/3), for any number of substeps.
    auto model = ArmModel::uniform(1, 0.4, 1.5);
    QVERIFY(model.ok());
    StabilityProblem p = paperProblem(*model, Eigen::VectorXd::Zero(1), IntegratorType::Rk4);
    p.kp[0] = 30.0;
    p.kv[0] = 2.0;
    p.dt = 0.01;
    const double inertia = 1.5 * 0.4 * 0.4 / 3.0;
    const double a = p.dt * p.kv[0] / inertia, b = p.dt * p.dt * p.kp[0] / inertia;
    Eigen::Matrix2d expected;
    expected << 1 - b / 2, p.dt * (1 - a / 2), -b / p.dt, 1 - a;
    for (int substeps : {1, 3, 8}) {
      p.substeps = substeps;
      QVERIFY((closedLoopStepMatrix(p) - expected).cwiseAbs().maxCoeff() < kMatrixTolerance);
    }
    // Semi-implicit Euler: q̇⁺ = q̇ − (a/dt)·... the split update [[1 − b, dt(1 − a)], [−b/dt, 1 − a]].
    p.integrator = IntegratorType::SemiImplicitEuler;
    p.substeps = 1;
    expected << 1 - b, p.dt * (1 - a), -b / p.dt, 1 - a;
    QVERIFY((closedLoopStepMatrix(p) - expected).cwiseAbs().maxCoeff() < kMatrixTolerance);
  }

  void openLoopIsMarginal() {
    const Scene scene = Scene::paperDefaults();
    const ArmModel model = *scene.armModel();
    for (IntegratorType integrator : {IntegratorType::Euler, IntegratorType::SemiImplicitEuler, IntegratorType::Rk4}) {
      StabilityProblem p = paperProblem(model, startPosture(scene), integrator);
      p.type = ControllerType::OpenLoop;
      const auto estimate = estimateStability(p);
      QVERIFY(estimate.ok());
      QVERIFY(std::abs(estimate->spectralRadius - 1.0) < 1e-9);
      QVERIFY(estimate->stable());
    }
  }

  void paperSettingsPerIntegrator() {
    // DESIGN.md section 6: explicit Euler holds, semi-implicit diverges. At the paper's gains
    // dt·Kp/Kv = 1 exactly, which puts every explicit-Euler mode on |λ| = 1: det Φ_mode =
    // 1 − a + b with b = a. RK4 with the torque held (what the simulation does) is unstable too.
    const Scene scene = Scene::paperDefaults();
    const ArmModel model = *scene.armModel();
    const Eigen::VectorXd q0 = startPosture(scene);
    const double euler = estimateStability(paperProblem(model, q0, IntegratorType::Euler))->spectralRadius;
    const double semi = estimateStability(paperProblem(model, q0, IntegratorType::SemiImplicitEuler))->spectralRadius;
    const double rk4 = estimateStability(paperProblem(model, q0, IntegratorType::Rk4))->spectralRadius;
    qInfo("paper settings, PD: spectral radius euler %.17g, semi-implicit %.6f, rk4 %.6f", euler, semi, rk4);
    QVERIFY(std::abs(euler - 1.0) < 1e-9);
    QVERIFY(semi > 1.5);
    QVERIFY(rk4 > 1.2);
  }

  void predictionMatchesTheSimulation_data() {
    QTest::addColumn<int>("integrator");
    QTest::addColumn<double>("dt");
    QTest::addColumn<double>("kv");
    QTest::newRow("semi-implicit 5 ms (paper)") << int(IntegratorType::SemiImplicitEuler) << 0.005 << 0.02;
    QTest::newRow("euler 6 ms") << int(IntegratorType::Euler) << 0.006 << 0.02;
    QTest::newRow("euler 5 ms, kv 0.03 (more damping, unstable)") << int(IntegratorType::Euler) << 0.005 << 0.03;
    QTest::newRow("euler 4 ms") << int(IntegratorType::Euler) << 0.004 << 0.02;
    QTest::newRow("semi-implicit 1 ms") << int(IntegratorType::SemiImplicitEuler) << 0.001 << 0.02;
    QTest::newRow("rk4 2 ms") << int(IntegratorType::Rk4) << 0.002 << 0.02;
  }

  void predictionMatchesTheSimulation() {
    QFETCH(int, integrator);
    QFETCH(double, dt);
    QFETCH(double, kv);
    Scene scene = Scene::paperDefaults();
    scene.simulation.integrator = static_cast<IntegratorType>(integrator);
    scene.simulation.dt = dt;
    scene.controller.kv = kv;
    const auto run = simulate(scene, ControllerType::Pd);
    QVERIFY(run.ok());
    QVERIFY(run->spectralRadius.has_value());
    const double rho = *run->spectralRadius;
    qInfo("rho %.6f, status %s, max posture error %.3g", rho,
          std::string(toString(run->outcome.status)).c_str(), run->summary.maxPostureError);
    // Stable loops keep slow modes just below 1 (heavy modes, weak gains); unstable ones are
    // chosen clearly above.
    if (rho > 1.0 + 1e-3) {
      QCOMPARE(statusName(run->outcome.status), statusName(RunStatus::Diverged));
      QVERIFY(!run->outcome.hint.empty());
    } else {
      QVERIFY(rho < 1.0);
      QCOMPARE(statusName(run->outcome.status), statusName(RunStatus::Ok));
      QCOMPARE(run->steps, controlSteps(scene));
    }
  }
};

QTEST_APPLESS_MAIN(TestStabilityEstimate)
#include "test_stability_estimate.moc"
