// SPDX-License-Identifier: GPL-3.0-or-later
// The stability estimate: its one-step matrices against hand-formed ones, and its prediction
// against the simulation (ρ > 1 diverges, ρ < 1 does not).
#include <QtTest/QtTest>

#include <cmath>

#include <Eigen/LU>

#include "posturelab/dynamics/mass_matrix.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/sim/path_stability.hpp"
#include "posturelab/sim/stability_estimate.hpp"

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

/// Issue 13's falling arm: 9 links of 0.1 m, 0.4 kg, g = 9.81, starting near upright at
/// (0.2, 0.1, 1.2), feedforward kp 2, kv 0.05, RK4 at 2 ms.
Scene gravityScene() {
  Scene scene = Scene::paperDefaults();
  scene.obstacles.clear();
  scene.arm.definition.links.assign(9, LinkDefinition{});
  for (LinkDefinition& link : scene.arm.definition.links) {
    link.length = 0.1;
    link.mass = 0.4;
  }
  scene.arm.definition.gravity = 9.81;
  scene.path.waypoints = {Posture(0.2, 0.1, 1.2), Posture(0.3, 0.0, 1.0)};
  scene.controller.type = ControllerType::Feedforward;
  scene.controller.kp = 2.0;
  scene.controller.kv = 0.05;
  scene.simulation.integrator = IntegratorType::Rk4;
  scene.simulation.dt = 0.002;
  return scene;
}

/// The loop of a scene at time t of its desired trajectory, as simulate() poses it.
StabilityProblem sceneProblem(const Scene& scene, const ArmModel& model, double t) {
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  DesiredState s(trajectory.links());
  trajectory.evaluate(t, s);
  StabilityProblem p;
  p.plant = &model;
  p.controller = &model;
  p.posture = s.q;
  p.velocity = s.qd;
  p.acceleration = s.qdd;
  p.type = scene.controller.type;
  p.kp = scene.controllerSettings()->kp;
  p.kv = scene.controllerSettings()->kv;
  p.dt = scene.simulation.dt;
  p.integrator = scene.simulation.integrator;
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
      QCOMPARE(int(estimate->label), int(StabilityLabel::Marginal));
    }
  }

  void paperSettingsPerIntegrator() {
    // docs/design.md section 6: explicit Euler holds, semi-implicit diverges. At the paper's gains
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
  void gravityCaseIsUnstable() {
    // The gains against M alone said ρ = 0.999981 ("stable") and the arm fell over; the real
    // step's Jacobian has gravity's stiffness ∂g/∂q in it: ρ ≈ 1.0163.
    const Scene scene = gravityScene();
    const auto run = simulate(scene, ControllerType::Feedforward);
    QVERIFY(run.ok());
    QVERIFY(run->spectralRadius.has_value());
    qInfo("gravity case: rho %.6f (%s), max posture error %.3g rad; %s", *run->spectralRadius,
          std::string(toString(run->stabilityLabel)).c_str(), run->summary.maxPostureError, run->stabilityNote.c_str());
    QVERIFY(std::abs(*run->spectralRadius - 1.0163) < 1e-4);
    QCOMPARE(int(run->stabilityLabel), int(StabilityLabel::Unstable));
    QVERIFY(!run->stabilityNote.empty());
    QVERIFY(run->summary.maxPostureError > 1.0);  // and it does fall
    // Without gravity the same loop is stable.
    Scene flat = scene;
    flat.arm.definition.gravity = 0.0;
    const auto level = simulate(flat, ControllerType::Feedforward);
    QVERIFY(level.ok());
    QVERIFY(*level->spectralRadius < 1.0);
  }

  void paperFeedforwardUnderEulerIsMarginal() {
    // Kv = dt·Kp: the paper's own gains put every explicit-Euler mode on |λ| = 1; the real
    // step at the start (at rest, first acceleration of the bang-bang profile) keeps that.
    const Scene scene = Scene::paperDefaults();
    const auto run = simulate(scene, ControllerType::Feedforward);
    QVERIFY(run.ok());
    qInfo("paper feedforward: rho - 1 = %.3g; along the path max %s at t = %.2f s (growth %.3g)",
          *run->spectralRadius - 1.0, formatSpectralRadius(run->pathStability->spectralRadius).c_str(),
          run->pathStability->time, run->pathStability->growth);
    QCOMPARE(int(run->stabilityLabel), int(StabilityLabel::Marginal));
    QVERIFY(run->stabilityNote.empty());  // no warning: it runs fine
    QVERIFY(run->pathStability.has_value());
    QCOMPARE(run->pathStability->samples, kPathStabilitySamples + 1);
    QVERIFY(run->pathStability->time > 0.0);  // the moving arm is where ρ is largest
    QVERIFY(run->pathStability->growth < kPathGrowthWarning);
  }

  void linearModelMatchesTheRealStep_data() {
    QTest::addColumn<int>("scene");
    QTest::addColumn<int>("integrator");
    QTest::addColumn<int>("controller");
    QTest::addColumn<double>("t");
    for (int integrator : {int(IntegratorType::Euler), int(IntegratorType::SemiImplicitEuler), int(IntegratorType::Rk4)}) {
      const QByteArray name = toString(static_cast<IntegratorType>(integrator)).data();
      QTest::newRow("paper start " + name) << 0 << integrator << int(ControllerType::Feedforward) << 0.0;
      QTest::newRow("paper t = 4 s " + name) << 0 << integrator << int(ControllerType::Feedforward) << 4.0;
      QTest::newRow("gravity start " + name) << 1 << integrator << int(ControllerType::Feedforward) << 0.0;
      QTest::newRow("gravity computed torque " + name) << 1 << integrator << int(ControllerType::ComputedTorque) << 0.0;
      QTest::newRow("gravity pd t = 3 s " + name) << 1 << integrator << int(ControllerType::Pd) << 3.0;
    }
  }

  void linearModelMatchesTheRealStep() {
    // The map's analytic composition against finite differences of RigidPlant::step under the
    // Controller: exact at rest up to the difference steps, O(h·|q̈_d|) while moving.
    QFETCH(int, scene);
    QFETCH(int, integrator);
    QFETCH(int, controller);
    QFETCH(double, t);
    Scene s = scene == 0 ? Scene::paperDefaults() : gravityScene();
    s.controller.type = static_cast<ControllerType>(controller);
    if (s.controller.type == ControllerType::ComputedTorque) {
      s.controller.kp = 100.0;
      s.controller.kv = 25.0;  // not critically damped: a double root would be ill-conditioned
    }
    s.simulation.integrator = static_cast<IntegratorType>(integrator);
    const ArmModel model = *s.armModel();
    const StabilityProblem p = sceneProblem(s, model, t);
    const Eigen::MatrixXd real = stepJacobian(p);
    const Eigen::MatrixXd linear = closedLoopStepMatrix(p);
    const double difference = (real - linear).cwiseAbs().maxCoeff() / real.cwiseAbs().maxCoeff();
    const double rhoReal = spectralRadius(real), rhoLinear = spectralRadius(linear);
    qInfo("relative matrix difference %.3g; rho real %.12f, linear %.12f", difference, rhoReal, rhoLinear);
    // One Euler or semi-implicit step is linear in the state's Jacobian at its start: the two
    // agree to the difference steps. RK4's later stages sit at states moved by h·q̇_d, where the
    // arm's Jacobian differs: the linear model is exact at rest only (what the map uses).
    const bool movingRk4 = t > 0.0 && s.simulation.integrator == IntegratorType::Rk4;
    QVERIFY(difference < (movingRk4 ? 1e-3 : 1e-6));
    QVERIFY(std::abs(rhoReal - rhoLinear) < (movingRk4 ? 1e-3 : 1e-6));
  }

  void labelsAndDigits() {
    QCOMPARE(int(classifyStability(1.0 - 2e-9)), int(StabilityLabel::Stable));
    QCOMPARE(int(classifyStability(1.0 - 5e-10)), int(StabilityLabel::Marginal));
    QCOMPARE(int(classifyStability(1.0 + 5e-10)), int(StabilityLabel::Marginal));
    QCOMPARE(int(classifyStability(1.0 + 2e-9)), int(StabilityLabel::Unstable));
    QCOMPARE(int(classifyStability(std::nan(""))), int(StabilityLabel::Unstable));
    QCOMPARE(formatSpectralRadius(1.0), std::string("1"));
    QCOMPARE(formatSpectralRadius(1.0 - 2.7e-5, "-"), std::string("1 - 2.7e-5"));
    QCOMPARE(formatSpectralRadius(1.0 + 0.0163), std::string("1 + 0.016"));
    QCOMPARE(formatSpectralRadius(1.0 - 6.6e-14), std::string("1 \u2212 6.6e-14"));
    QCOMPARE(formatSpectralRadius(3.0617), std::string("3.062"));
    QCOMPARE(formatSpectralRadius(0.5), std::string("0.5"));
  }
};

QTEST_APPLESS_MAIN(TestStabilityEstimate)
#include "test_stability_estimate.moc"
