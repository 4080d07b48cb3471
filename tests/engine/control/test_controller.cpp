// SPDX-License-Identifier: GPL-3.0-or-later
// The four control laws against their formulas (computed torque against M·a + h from the mass
// matrix and bias forces), and one whole control + plant step without heap allocation.
//
// Two guards watch the step: every operator new of the process is counted
// (support/allocation_counter.hpp), and Eigen's heap guard sees Eigen's own allocations, which
// use malloc (support/eigen_malloc_guard.hpp: counted here, an assertion inside the engine).
#define EIGEN_RUNTIME_NO_MALLOC
#include "support/eigen_malloc_guard.hpp"
#include "support/allocation_counter.hpp"

#include <vector>

#include <QtTest/QtTest>

#include "posturelab/dynamics/bias_forces.hpp"
#include "posturelab/control/controller.hpp"
#include "posturelab/control/feedforward_torque.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"
#include "posturelab/plant/rigid_plant.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

namespace {

struct Fixture {
  Fixture() : scene(Scene::paperDefaults()), model(*scene.armModel()), n(model.links()),
              desired(n), q(n), qd(n), tauFf(n), tau(n) {
    trajectoryTime = 3.1;
    kp = Eigen::VectorXd::LinSpaced(n, 1.0, 5.0);
    kv = Eigen::VectorXd::LinSpaced(n, 0.01, 0.05);
    const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
    trajectory.evaluate(trajectoryTime, desired);
    q = desired.q + Eigen::VectorXd::LinSpaced(n, -0.01, 0.02);
    qd = desired.qd + Eigen::VectorXd::LinSpaced(n, 0.03, -0.01);
    tauFf = Eigen::VectorXd::LinSpaced(n, 0.002, -0.003);
  }
  Scene scene;
  ArmModel model;
  int n;
  double trajectoryTime;
  DesiredState desired;
  Eigen::VectorXd q, qd, tauFf, tau, kp, kv;
};

constexpr double kLawTolerance = 1e-14;

}  // namespace

class TestController : public QObject {
  Q_OBJECT

 private slots:
  void pdFeedforwardAndOpenLoop() {
    Fixture f;
    const Eigen::VectorXd pd = (f.kv.array() * (f.desired.qd - f.qd).array() +
                                f.kp.array() * (f.desired.q - f.q).array()).matrix();
    Controller pdLaw(f.model, ControllerType::Pd, f.kp, f.kv);
    pdLaw.torque(f.desired, f.tauFf, f.q, f.qd, f.tau);
    QVERIFY((f.tau - pd).cwiseAbs().maxCoeff() < kLawTolerance);
    Controller ffLaw(f.model, ControllerType::Feedforward, f.kp, f.kv);
    ffLaw.torque(f.desired, f.tauFf, f.q, f.qd, f.tau);
    QVERIFY((f.tau - (f.tauFf + pd)).cwiseAbs().maxCoeff() < kLawTolerance);
    Controller openLaw(f.model, ControllerType::OpenLoop, f.kp, f.kv);
    openLaw.torque(f.desired, f.tauFf, f.q, f.qd, f.tau);
    QCOMPARE(f.tau, f.tauFf);
    QVERIFY(ffLaw.usesFeedforward() && openLaw.usesFeedforward() && !pdLaw.usesFeedforward());
  }

  void computedTorqueIsMassMatrixTimesCommandPlusBias() {
    Fixture f;
    DynamicsWorkspace ws(f.model);
    Eigen::MatrixXd M(f.n, f.n);
    Eigen::VectorXd h(f.n);
    massMatrix(f.model, ws, f.q, M);
    biasForces(f.model, ws, f.q, f.qd, h);
    const Eigen::VectorXd a = (f.desired.qdd.array() + f.kv.array() * (f.desired.qd - f.qd).array() +
                               f.kp.array() * (f.desired.q - f.q).array()).matrix();
    const Eigen::VectorXd expected = M * a + h;
    Controller law(f.model, ControllerType::ComputedTorque, f.kp, f.kv);
    law.torque(f.desired, f.tauFf, f.q, f.qd, f.tau);
    QVERIFY((f.tau - expected).cwiseAbs().maxCoeff() < 1e-12 * (1e-3 + expected.cwiseAbs().maxCoeff()));
  }

  void heapGuardsAreArmed() {
    // Both guards see an allocation: a dynamic Eigen temporary, and a std::vector.
    const int failedBefore = testing::failedEigenChecks.load();
    const long newBefore = testing::heapAllocations.load();
    const Eigen::VectorXd a = Eigen::VectorXd::Ones(8);
    Eigen::internal::set_is_malloc_allowed(false);
    const double norm = (a + a).eval().norm();
    Eigen::internal::set_is_malloc_allowed(true);
    const std::vector<double> buffer(8, norm);
    QVERIFY(testing::failedEigenChecks.load() > failedBefore);
    QVERIFY(testing::heapAllocations.load() > newBefore);
    QCOMPARE(buffer.front(), norm);
  }

  void stepAllocatesNothing() {
    Fixture f;
    const DesiredTrajectory trajectory = makeDesiredTrajectory(f.scene);
    FeedforwardTorque feedforward(f.model, trajectory);
    RigidPlant euler(f.model, IntegratorType::Euler, 1);
    RigidPlant rk4(f.model, IntegratorType::Rk4, 3);
    euler.reset(f.q, f.qd);
    rk4.reset(f.q, f.qd);
    for (ControllerType type : {ControllerType::Feedforward, ControllerType::Pd,
                                ControllerType::OpenLoop, ControllerType::ComputedTorque}) {
      Controller law(f.model, type, f.kp, f.kv);
      const long before = testing::heapAllocations.load();
      const int failedBefore = testing::failedEigenChecks.load();
      Eigen::internal::set_is_malloc_allowed(false);
      for (int k = 0; k < 10; ++k) {
        trajectory.evaluate(k * 0.005, f.desired);
        feedforward.torque(f.desired, f.tauFf);
        law.torque(f.desired, f.tauFf, euler.q(), euler.qd(), f.tau);
        euler.step(f.tau, 0.005);
        rk4.step(f.tau, 0.005);
      }
      Eigen::internal::set_is_malloc_allowed(true);
      QCOMPARE(testing::heapAllocations.load() - before, 0L);
      QCOMPARE(testing::failedEigenChecks.load() - failedBefore, 0);
    }
  }
};

QTEST_APPLESS_MAIN(TestController)
#include "test_controller.moc"
