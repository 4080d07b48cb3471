// SPDX-License-Identifier: GPL-3.0-or-later
// The largest stable gains are a property of the scene and the axes' ends, not of the grid:
// refined on the ρ = 1 edge, the suggestion at three grid resolutions agrees within its
// stated bracket, where the grid's own best point moves with the resolution.
#include <QtTest/QtTest>

#include <cmath>

#include "posturelab/model/scene.hpp"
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
