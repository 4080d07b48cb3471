// SPDX-License-Identifier: GPL-3.0-or-later
// The largest stable gains are a property of the scene and the axes' ends, not of the grid:
// refined on the ρ = 1 edge, the suggestion at three grid resolutions agrees within its
// stated bracket, where the grid's own best point moves with the resolution; and the spectral
// radius of the real step's Jacobian (estimateSceneStability, not the map's model) says the same:
// stable at the suggestion, some Kv stable just below it, and none just above it.
#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>

#include "posturelab/model/scene.hpp"
#include "posturelab/sim/scene_stability.hpp"
#include "posturelab/sim/stability_map.hpp"

using namespace posturelab;

namespace {

/// The Stability dock's axes for the paper's gains (a tenth to ten times, log-spaced), `count`
/// values each, under `integrator`.
StabilityMap dockMap(const Scene& scene, int count, IntegratorType integrator) {
  const auto kp = axisValues({0.4, 40.0, count, true}, "kp");
  const auto kv = axisValues({0.002, 0.2, count, true}, "kv");
  if (!kp || !kv) qFatal("axes");
  auto maps = computeStabilityMaps(scene, *kp, *kv, {integrator});
  if (!maps) qFatal("%s", maps.error().c_str());
  return maps->front();
}

/// ρ of the real one-step map (finite differences of the plant's step under the controller) of
/// `scene` with uniform gains (kp, kv) under `integrator`.
double directRho(Scene scene, double kp, double kv, IntegratorType integrator) {
  scene.controller.kp = kp;
  scene.controller.kv = kv;
  scene.simulation.integrator = integrator;
  const auto estimate = estimateSceneStability(scene, scene.controller.type);
  if (!estimate) qFatal("%s", estimate.error().c_str());
  return estimate->spectralRadius;
}

/// How far past the edge [-, relative to Kp] "just above" and "just below" are: ten times the
/// tolerance the suggestion is refined to.
constexpr double kStep = 10.0 * kSuggestionRelativeTolerance;

}  // namespace

class TestStabilitySuggestion : public QObject {
  Q_OBJECT

 private slots:
  void suggestionDoesNotMoveWithTheGrid_data() {
    QTest::addColumn<int>("integrator");
    QTest::newRow("Euler") << int(IntegratorType::Euler);
    QTest::newRow("semi-implicit Euler") << int(IntegratorType::SemiImplicitEuler);
    QTest::newRow("Runge-Kutta 4") << int(IntegratorType::Rk4);
  }

  void suggestionDoesNotMoveWithTheGrid() {
    QFETCH(int, integrator);
    Scene scene = Scene::paperDefaults();
    std::vector<SuggestedGains> refined, grid;
    for (const int count : {21, 41, 81}) {
      const StabilityMap map = dockMap(scene, count, static_cast<IntegratorType>(integrator));
      QVERIFY(map.suggestion.has_value());
      const auto onGrid = largestStableGains(map);
      QVERIFY(onGrid.has_value());
      refined.push_back(*map.suggestion);
      grid.push_back(*onGrid);
      qInfo("%d × %d: grid Kp %.6g, Kv %.6g; refined Kp %.9g (+%.2g), Kv %.6g, rho %.12g", count, count, onGrid->kp,
            onGrid->kv, map.suggestion->kp, map.suggestion->kpBracket, map.suggestion->kv, map.suggestion->rho);
      // stable, and never below the grid's point
      QVERIFY(map.suggestion->rho < 1.0 - kStabilityTolerance);
      QVERIFY(map.suggestion->kp >= onGrid->kp);
      // the edge lies inside the Kp axis here: bisected, to the stated relative width
      QVERIFY(map.suggestion->kpBracket > 0.0);
      QVERIFY(map.suggestion->kpBracket <= kSuggestionRelativeTolerance * (map.suggestion->kp + map.suggestion->kpBracket));
    }
    // the three agree within their brackets: each edge [kp, kp + bracket] overlaps the others
    for (const SuggestedGains& a : refined)
      for (const SuggestedGains& b : refined) QVERIFY(a.kp <= b.kp + b.kpBracket && b.kp <= a.kp + a.kpBracket);
    // where the grid alone disagrees with itself by far more
    const double gridSpread = std::max({grid[0].kp, grid[1].kp, grid[2].kp}) - std::min({grid[0].kp, grid[1].kp, grid[2].kp});
    QVERIFY(gridSpread > 100.0 * kSuggestionRelativeTolerance * refined[0].kp);
  }

  void edgeIsTheSpectralRadiusEdge_data() { suggestionDoesNotMoveWithTheGrid_data(); }

  void edgeIsTheSpectralRadiusEdge() {
    QFETCH(int, integrator);
    const auto type = static_cast<IntegratorType>(integrator);
    const Scene scene = Scene::paperDefaults();
    const StabilityMap map = dockMap(scene, 41, type);
    QVERIFY(map.suggestion.has_value());
    const SuggestedGains& best = *map.suggestion;
    const double below = best.kp * (1.0 - kStep), above = (best.kp + best.kpBracket) * (1.0 + kStep);
    // Kp is stable when some Kv of the axis is: 400 log-spaced values and, finely, ±1 % about
    // the suggestion's, inside the axis (under explicit Euler the stable set ends in a sliver
    // between ρ = 1 lines that meet at the edge: the suggestion's own Kv is not stable a little
    // below it; under semi-implicit Euler the suggestion is at the axis' Kv = 0.002 and the
    // stable set goes on below it, so the edge is the axis' too)
    const auto axis = axisValues({0.002, 0.2, 400, true}, "kv");
    QVERIFY(axis.ok());
    std::vector<double> kv = *axis;
    constexpr int kFine = 1000;
    for (int i = 0; i <= kFine; ++i)
      kv.push_back(std::clamp(best.kv * (1.0 + 0.01 * (2.0 * i / kFine - 1.0)), axis->front(), axis->back()));
    const auto smallestOverKv = [&](double kp) {
      double smallest = directRho(scene, kp, best.kv, type);
      for (const double v : kv) smallest = std::min(smallest, directRho(scene, kp, v, type));
      return smallest;
    };
    const double atBest = directRho(scene, best.kp, best.kv, type);
    const double atBelow = smallestOverKv(below);
    const double smallestAbove = smallestOverKv(above);
    qInfo("%s: Kp %.9g (+%.2g), Kv %.6g: rho %.12g there; smallest rho over Kv %.12g at Kp %.9g, %.12g at Kp %.9g",
          QTest::currentDataTag(), best.kp, best.kpBracket, best.kv, atBest, atBelow, below, smallestAbove, above);
    QVERIFY(std::abs(atBest - best.rho) < 1e-9);  // the map's model is the real step's Jacobian at rest
    QVERIFY(atBest < 1.0 - kStabilityTolerance);
    QVERIFY(atBelow < 1.0 - kStabilityTolerance);
    QVERIFY(smallestAbove > 1.0 + kStabilityTolerance);
  }

  void axisEndIsExact() {
    // Kp up to 4, below the Euler edge at ≈ 6.91: the axis' last row is stable, the suggestion
    // is its end exactly, bracket 0
    const Scene scene = Scene::paperDefaults();
    const auto kp = axisValues({0.4, 4.0, 21, true}, "kp");
    const auto kv = axisValues({0.002, 0.2, 21, true}, "kv");
    QVERIFY(kp.ok() && kv.ok());
    const auto maps = computeStabilityMaps(scene, *kp, *kv, {IntegratorType::Euler});
    QVERIFY(maps.ok());
    const StabilityMap& map = maps->front();
    QVERIFY(map.suggestion.has_value());
    QCOMPARE(map.suggestion->kp, 4.0);
    QCOMPARE(map.suggestion->kpBracket, 0.0);
    QVERIFY(map.suggestion->rho < 1.0 - kStabilityTolerance);
  }
};

QTEST_APPLESS_MAIN(TestStabilitySuggestion)
#include "test_stability_suggestion.moc"
