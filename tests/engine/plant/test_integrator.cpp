// SPDX-License-Identifier: GPL-3.0-or-later
// Orders of accuracy of the three integrators on a known ODE, and the rigid plant against the
// closed-form small-angle pendulum and against energy conservation.
#include <QtTest/QtTest>

#include <cmath>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/energy.hpp"
#include "posturelab/plant/integrator.hpp"
#include "posturelab/plant/rigid_plant.hpp"

using namespace posturelab;

namespace {

/// q̈ = −ω² q, q(0) = 1, q̇(0) = 0: q(t) = cos ωt.
class Oscillator final : public SecondOrderSystem {
 public:
  explicit Oscillator(double omega) : omega_(omega) {}
  void acceleration(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>&,
                    Eigen::Ref<Eigen::VectorXd> qdd) override {
    qdd = -omega_ * omega_ * q;
  }

 private:
  double omega_;
};

constexpr double kOmega = 2.0;
constexpr double kHorizon = 1.0;  // [s]

double globalError(IntegratorType type, int steps) {
  Oscillator system(kOmega);
  IntegratorWorkspace workspace(1);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 1.0);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(1);
  const double dt = kHorizon / steps;
  for (int k = 0; k < steps; ++k) integrateStep(type, system, q, qd, dt, workspace);
  return std::hypot(q[0] - std::cos(kOmega * kHorizon), qd[0] + kOmega * std::sin(kOmega * kHorizon));
}

double observedOrder(IntegratorType type, int steps) {
  return std::log2(globalError(type, steps) / globalError(type, 2 * steps));
}

}  // namespace

class TestIntegrator : public QObject {
  Q_OBJECT

 private slots:
  void ordersOfAccuracy() {
    // Observed order log2(e(dt)/e(dt/2)): 1 for both Euler variants, 4 for RK4.
    constexpr double kOrderTolerance = 0.1;
    const double euler = observedOrder(IntegratorType::Euler, 2000);
    const double semi = observedOrder(IntegratorType::SemiImplicitEuler, 2000);
    const double rk4 = observedOrder(IntegratorType::Rk4, 100);
    qInfo("observed orders: euler %.4f, semi-implicit %.4f, rk4 %.4f", euler, semi, rk4);
    QVERIFY(std::abs(euler - 1.0) < kOrderTolerance);
    QVERIFY(std::abs(semi - 1.0) < kOrderTolerance);
    QVERIFY(std::abs(rk4 - 4.0) < kOrderTolerance);
  }

  void semiImplicitEulerKeepsTheOscillatorBounded() {
    // Explicit Euler gains energy every step (|1 + i ω dt| > 1); the symplectic split does not.
    Oscillator system(kOmega);
    IntegratorWorkspace workspace(1);
    Eigen::VectorXd qE = Eigen::VectorXd::Constant(1, 1.0), qdE = Eigen::VectorXd::Zero(1);
    Eigen::VectorXd qS = qE, qdS = qdE;
    for (int k = 0; k < 10000; ++k) {
      integrateStep(IntegratorType::Euler, system, qE, qdE, 0.01, workspace);
      integrateStep(IntegratorType::SemiImplicitEuler, system, qS, qdS, 0.01, workspace);
    }
    const auto energy = [](double q, double qd) { return 0.5 * qd * qd + 0.5 * kOmega * kOmega * q * q; };
    QVERIFY(energy(qE[0], qdE[0]) > 2.0 * energy(1.0, 0.0));
    QVERIFY(std::abs(energy(qS[0], qdS[0]) / energy(1.0, 0.0) - 1.0) < 0.05);
  }

  void pendulumMatchesSmallAngleClosedForm() {
    // One uniform beam hanging under gravity: θ̈ = −(3g/2L) sin θ about q = −π/2, so for a small
    // swing θ0, θ(t) ≈ θ0 cos(ωt), ω² = 3g/(2L); the O(θ0²) frequency shift is below 1e-6 rad here.
    constexpr double kLength = 0.5, kMass = 2.0, kGravity = 9.81, kSwing = 0.01;
    constexpr double kClosedFormTolerance = 5e-6;  // [rad]
    auto model = ArmModel::uniform(1, kLength, kMass, kGravity);
    QVERIFY(model.ok());
    RigidPlant plant(*model, IntegratorType::Rk4, 10);
    plant.reset(Eigen::VectorXd::Constant(1, -M_PI / 2 + kSwing), Eigen::VectorXd::Zero(1));
    const double omega = std::sqrt(3.0 * kGravity / (2.0 * kLength));
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(1);
    const double dt = 0.001;
    double worst = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      plant.step(tau, dt);
      const double expected = kSwing * std::cos(omega * k * dt);
      worst = std::max(worst, std::abs(plant.q()[0] + M_PI / 2 - expected));
    }
    qInfo("pendulum vs small-angle closed form over 2 s: max %.3g rad", worst);
    QVERIFY(worst < kClosedFormTolerance);
  }

  void freeArmConservesEnergyUnderRk4() {
    // A free 4-link arm under gravity with τ = 0: RK4 at 1 ms keeps T + V to 1e-7 relative.
    constexpr double kEnergyTolerance = 1e-7;
    auto model = ArmModel::uniform(4, 0.2, 0.5, 9.81);
    QVERIFY(model.ok());
    RigidPlant plant(*model, IntegratorType::Rk4, 4);
    Eigen::VectorXd q0(4), qd0(4);
    q0 << 0.3, -0.5, 0.8, 0.2;
    qd0 << 1.0, -0.5, 0.3, 2.0;
    plant.reset(q0, qd0);
    DynamicsWorkspace ws(*model);
    const double e0 = kineticEnergy(*model, ws, q0, qd0) + potentialEnergy(*model, ws, q0);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(4);
    for (int k = 0; k < 1000; ++k) plant.step(tau, 0.001);
    const double e1 = kineticEnergy(*model, ws, plant.q(), plant.qd()) + potentialEnergy(*model, ws, plant.q());
    qInfo("energy drift over 1 s: %.3g relative", std::abs(e1 - e0) / std::abs(e0));
    QVERIFY(std::abs(e1 - e0) < kEnergyTolerance * std::abs(e0));
  }

  void substepsEqualSmallerSteps() {
    // One control step with s substeps is s plant steps of dt/s with the same held torque.
    auto model = ArmModel::uniform(3, 0.1, 0.3);
    QVERIFY(model.ok());
    RigidPlant coarse(*model, IntegratorType::Euler, 5);
    RigidPlant fine(*model, IntegratorType::Euler, 1);
    Eigen::VectorXd q0(3), tau(3);
    q0 << 0.1, 0.2, 0.3;
    tau << 0.01, -0.02, 0.005;
    coarse.reset(q0, Eigen::VectorXd::Zero(3));
    fine.reset(q0, Eigen::VectorXd::Zero(3));
    coarse.step(tau, 0.01);
    for (int j = 0; j < 5; ++j) fine.step(tau, 0.002);
    QCOMPARE(coarse.q(), fine.q());
    QCOMPARE(coarse.qd(), fine.qd());
  }
};

QTEST_APPLESS_MAIN(TestIntegrator)
#include "test_integrator.moc"
