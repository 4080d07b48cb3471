// SPDX-License-Identifier: GPL-3.0-or-later
// τ_ff = μ(z)·z̈ + ν(z, ż) (13)(14): linear in z̈, ν quadratic in ż without gravity and friction,
// μ = M(q_d)·Jλ·η′ against the mass matrix, and the off-line table equals on-line evaluation.
#include <QtTest/QtTest>

#include <cmath>

#include "posturelab/dynamics/bias_forces.hpp"
#include "posturelab/control/feedforward_torque.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

namespace {
constexpr double kDecompositionTolerance = 1e-13;  // relative to the torque scale
double scaleOf(const Eigen::VectorXd& v) { return 1e-3 + v.cwiseAbs().maxCoeff(); }
}  // namespace

class TestFeedforwardTorque : public QObject {
  Q_OBJECT

 private slots:
  void linearInZddot() {
    const Scene scene = Scene::paperDefaults();
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    FeedforwardTorque feedforward(*scene.armModel(), trajectory);
    const int n = trajectory.links();
    Eigen::VectorXd tau(n), nu(n), mu(n);
    for (double z : {0.1, 0.45, 0.8}) {
      feedforward.mu(z, mu);
      feedforward.nu(z, 0.3, nu);
      for (double zddot : {-2.0, 0.7, 5.0}) {
        feedforward.torque(z, 0.3, zddot, tau);
        const Eigen::VectorXd expected = mu * zddot + nu;
        QVERIFY((tau - expected).cwiseAbs().maxCoeff() < kDecompositionTolerance * scaleOf(tau));
      }
    }
  }

  void nuIsQuadraticInZdotWithoutGravity() {
    const Scene scene = Scene::paperDefaults();  // gravity 0, friction 0
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    FeedforwardTorque feedforward(*scene.armModel(), trajectory);
    const int n = trajectory.links();
    Eigen::VectorXd one(n), two(n), zero(n);
    feedforward.nu(0.6, 0.0, zero);
    QVERIFY(zero.cwiseAbs().maxCoeff() < 1e-16);
    feedforward.nu(0.6, 0.25, one);
    feedforward.nu(0.6, 0.5, two);
    QVERIFY(one.cwiseAbs().maxCoeff() > 1e-6);  // not trivially zero
    QVERIFY((two - 4.0 * one).cwiseAbs().maxCoeff() < kDecompositionTolerance * scaleOf(two));
  }

  void muIsMassMatrixTimesPathTangent() {
    // μ(z) = M(q_d) Jλ η′(z), with M from the composite-rigid-body algorithm, and with gravity
    // ν(z, 0) = g(q_d) from the bias forces.
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.gravity = 9.81;
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    const ArmModel model = *scene.armModel();
    FeedforwardTorque feedforward(model, trajectory);
    const int n = trajectory.links();
    DynamicsWorkspace ws(model);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd mu(n), nu(n), g(n);
    const double z = 0.35;
    const Eigen::VectorXd q = trajectory.postureMap().jacobian() * trajectory.path().eta(z);
    massMatrix(model, ws, q, M);
    const Eigen::VectorXd expected = M * trajectory.postureMap().jacobian() * trajectory.path().deta(z);
    feedforward.mu(z, mu);
    QVERIFY((mu - expected).cwiseAbs().maxCoeff() < 1e-12 * scaleOf(expected));
    feedforward.nu(z, 0.0, nu);
    biasForces(model, ws, q, Eigen::VectorXd::Zero(n), g);
    QVERIFY((nu - g).cwiseAbs().maxCoeff() < 1e-12 * scaleOf(g));
  }

  void tableEqualsOnlineEvaluation() {
    const Scene scene = Scene::paperDefaults();
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    const ArmModel model = *scene.armModel();
    const int steps = controlSteps(scene);
    const FeedforwardTable table(model, trajectory, scene.simulation.dt, steps);
    QCOMPARE(table.rows(), steps + 1);
    FeedforwardTorque feedforward(model, trajectory);
    DesiredState desired(model.links());
    Eigen::VectorXd tau(model.links());
    for (int k = 0; k <= steps; k += 37) {
      trajectory.evaluate(k * scene.simulation.dt, desired);
      feedforward.torque(desired, tau);
      QCOMPARE(Eigen::VectorXd(table.torque(k)), tau);
    }
    // And a run with the table is bit-identical to one that evaluates τ_ff on-line.
    SimulationOptions options;
    options.feedforwardTable = &table;
    const auto offline = simulate(scene, ControllerType::Feedforward, options);
    SimulationOptions evaluated;
    evaluated.automaticTable = false;
    const auto online = simulate(scene, ControllerType::Feedforward, evaluated);
    const auto automatic = simulate(scene, ControllerType::Feedforward);
    QVERIFY(automatic.ok());
    QVERIFY(automatic->tableSeconds > 0.0);  // built its own
    QVERIFY(online->tableSeconds == 0.0);
    QVERIFY(offline.ok() && online.ok());
    QCOMPARE(offline->trace.rows(), online->trace.rows());
    for (int k = 0; k < online->trace.rows(); ++k)
      for (int c = 0; c < online->trace.columns(); ++c)
        QCOMPARE(offline->trace.value(k, c), online->trace.value(k, c));
    QCOMPARE(automatic->trace.rows(), online->trace.rows());
    for (int k = 0; k < online->trace.rows(); ++k)
      for (int c = 0; c < online->trace.columns(); ++c)
        QCOMPARE(automatic->trace.value(k, c), online->trace.value(k, c));
  }

  void tableRowsAreTheOnlineDesiredStates() {
    const Scene scene = Scene::paperDefaults();
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    const ArmModel model = *scene.armModel();
    const int steps = controlSteps(scene);
    const double dt = scene.simulation.dt;
    const FeedforwardTable table(model, trajectory, dt, steps);
    QCOMPARE(table.links(), model.links());
    QCOMPARE(FeedforwardTable::bytes(10, 1600), std::uint64_t{1601} * 48 * 8);
    DesiredState online(model.links()), offline(model.links());
    for (int k = 0; k <= steps; k += 53) {
      trajectory.evaluate(k * dt, online);
      table.desired(k, offline);
      QCOMPARE(offline.t, online.t);
      QCOMPARE(offline.z, online.z);
      QCOMPARE(offline.zdot, online.zdot);
      QCOMPARE(offline.zddot, online.zddot);
      QVERIFY(offline.lambda == online.lambda);
      QVERIFY(offline.tip == online.tip);
      QVERIFY(offline.q == online.q);
      QVERIFY(offline.qd == online.qd);
      QVERIFY(offline.qdd == online.qdd);
    }
  }
};

QTEST_APPLESS_MAIN(TestFeedforwardTorque)
#include "test_feedforward_torque.moc"
