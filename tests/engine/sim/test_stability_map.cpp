// SPDX-License-Identifier: GPL-3.0-or-later
// The stability map against a direct eigenvalue computation on the paper's arm: under explicit
// Euler with uniform gains the loop decouples into the modes of M⁻¹ (eigenvalues μ), each
// x⁺ = [[1, dt], [−dt·μ·Kp, 1 − dt·μ·Kv]] x, whose eigenvalues for an underdamped mode have
// |λ|² = det = 1 + μ·dt·(dt·Kp − Kv): ρ = 1 exactly on the line Kv = dt·Kp (the paper's gains).
#include <QtTest/QtTest>

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "posturelab/dynamics/dynamics_workspace.hpp"
#include "posturelab/dynamics/mass_matrix.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/sim/stability_map.hpp"

using namespace posturelab;

namespace {

/// Eigenvalues μ of M⁻¹ at the scene's start posture.
Eigen::VectorXd inverseMassEigenvalues(const Scene& scene) {
  const ArmModel model = *scene.armModel();
  const DesiredTrajectory trajectory = makeDesiredTrajectory(scene);
  DesiredState start(trajectory.links());
  trajectory.evaluate(0.0, start);
  DynamicsWorkspace ws(model);
  Eigen::MatrixXd M(model.links(), model.links());
  massMatrix(model, ws, start.q, M);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(M);
  return solver.eigenvalues().cwiseInverse();
}

/// max over modes of |λ| of [[1, dt], [−dt μ Kp, 1 − dt μ Kv]] (a 2 × 2 eigenvalue problem each).
double directRho(const Eigen::VectorXd& mu, double dt, double kp, double kv) {
  double rho = 0.0;
  for (double m : mu) {
    const double trace = 2.0 - dt * m * kv;
    const double det = 1.0 - dt * m * kv + dt * dt * m * kp;
    const std::complex<double> root = std::sqrt(std::complex<double>(trace * trace / 4.0 - det, 0.0));
    rho = std::max({rho, std::abs(trace / 2.0 + root), std::abs(trace / 2.0 - root)});
  }
  return rho;
}

}  // namespace

class TestStabilityMap : public QObject {
  Q_OBJECT

 private slots:
  void eulerMapIsMarginalOnTheLineKvEqualsDtKp() {
    const Scene scene = Scene::paperDefaults();
    const double dt = scene.simulation.dt;
    const Eigen::VectorXd mu = inverseMassEigenvalues(scene);
    // Kv axis = dt × Kp axis: the diagonal (i, i) is the line Kv = dt·Kp; it holds the paper's 4, 0.02.
    const auto kp = axisValues({0.5, 8.0, 16, false}, "kp");
    QVERIFY(kp.ok());
    std::vector<double> kv;
    for (double k : *kp) kv.push_back(dt * k);
    const auto maps = computeStabilityMaps(scene, *kp, kv, {IntegratorType::Euler});
    QVERIFY2(maps.ok(), maps.ok() ? "" : maps.error().c_str());
    const StabilityMap& map = maps->front();
    int onTheLine = 0;
    double worstOff = 0.0;
    for (std::size_t i = 0; i < kp->size(); ++i) {
      for (std::size_t j = 0; j < kv.size(); ++j) {
        const double expected = directRho(mu, dt, (*kp)[i], kv[j]);
        worstOff = std::max(worstOff, std::abs(map.at(i, j) - expected));
        QVERIFY(std::abs(map.at(i, j) - expected) < 1e-8);
      }
      // Underdamped: (μ·Kv)² < 4·μ·Kp for every mode; then |λ| = 1 exactly on the line.
      bool underdamped = true;
      for (double m : mu) underdamped = underdamped && (m * kv[i]) * (m * kv[i]) < 4.0 * m * (*kp)[i];
      if (!underdamped) continue;
      ++onTheLine;
      QCOMPARE(int(classifyStability(map.at(i, i))), int(StabilityLabel::Marginal));
    }
    qInfo("%d of %zu points on the line are underdamped in every mode; map vs direct: max |Δρ| = %.3g", onTheLine,
          kp->size(), worstOff);
    QVERIFY(onTheLine >= 8);
    // Beside the line, where the modes are underdamped: more Kv than dt·Kp damps (stable),
    // less lets Euler's own growth win (unstable).
    QVERIFY(map.at(4, 5) < 1.0 - 1e-9);
    QVERIFY(map.at(5, 4) > 1.0 + 1e-9);
  }

  void allIntegratorsAndTheSuggestion() {
    const Scene scene = Scene::paperDefaults();
    const auto kp = axisValues({0.1, 10.0, 9, true}, "kp");
    const auto kv = axisValues({0.001, 0.1, 9, true}, "kv");
    QVERIFY(kp.ok() && kv.ok());
    QVERIFY(std::abs((*kp)[4] - 1.0) < 1e-12);  // log-spaced: the middle of 0.1 … 10 is 1
    QCOMPARE(kp->back(), 10.0);
    const auto maps = computeStabilityMaps(scene, *kp, *kv,
                                           {IntegratorType::Euler, IntegratorType::SemiImplicitEuler, IntegratorType::Rk4});
    QVERIFY(maps.ok());
    QCOMPARE(int(maps->size()), 3);
    for (const StabilityMap& map : *maps) {
      QCOMPARE(map.rho.size(), kp->size() * kv->size());
      const auto suggestion = largestStableGains(map);
      QVERIFY(suggestion.has_value());
      QVERIFY(suggestion->rho < 1.0 - kStabilityTolerance);
      // Nothing stable has a larger Kp.
      for (std::size_t i = 0; i < kp->size(); ++i)
        for (std::size_t j = 0; j < kv->size(); ++j)
          if ((*kp)[i] > suggestion->kp) QVERIFY(classifyStability(map.at(i, j)) != StabilityLabel::Stable);
    }
  }

  void refusesBadAxesAndStopsWhenCancelled() {
    QVERIFY(!axisValues({1.0, 2.0, 0, false}, "kp").ok());
    QVERIFY(!axisValues({0.0, 2.0, 5, true}, "kp").ok());
    QVERIFY(!axisValues({-1.0, 2.0, 5, false}, "kv").ok());
    QVERIFY(!axisValues({1.0, std::nan(""), 5, false}, "kv").ok());
    QVERIFY(QString::fromStdString(axisValues({1.0, 2.0, 0, false}, "--kp").error()).startsWith("--kp"));
    std::atomic<bool> cancel{true};
    const auto maps = computeStabilityMaps(Scene::paperDefaults(), {1.0, 2.0}, {0.01}, {IntegratorType::Euler}, RunControl{&cancel, {}});
    QVERIFY(!maps.ok());
    QCOMPARE(QString::fromStdString(maps.error()), QStringLiteral("cancelled"));
  }
};

QTEST_APPLESS_MAIN(TestStabilityMap)
#include "test_stability_map.moc"
