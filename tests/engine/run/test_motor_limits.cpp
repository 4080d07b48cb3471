// SPDX-License-Identifier: GPL-3.0-or-later
// Real motors in a run: the applied torque clamped to ±torque_limit on both plants, the
// `saturated` column only with a limit (every other scene's trace keeps its columns), the
// summary's saturation fields; the time-optimal paper path's feedforward torque within f·limit
// (plus the measured grid slack) at every control step; and the paper's comparison under
// saturation: which controllers still track at f = 0.8 and f = 1; a run of every controller
// retimes the path once (with and without the workbench's cache).
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/run/run_scene.hpp"
#include "posturelab/run/run_scene_cache.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "posturelab/sim/simulation.hpp"

using namespace posturelab;

namespace {

/// The torque limit of the paper scene's motors [N·m]: the paper's own run (8 s bang-bang,
/// feedforward) peaks at 0.259 N·m (`posturelab-cli run scenes/paper.json --json`,
/// max_abs_torque), so 0.3 N·m motors carry it and the time-optimal timing is what they allow.
constexpr double kPaperTorqueLimit = 0.3;
/// What the feedforward torque of a time-optimal run may exceed f·limit by (documented slack).
constexpr double kGridSlack = 0.02;

Scene paperScene() {
  auto scene = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  return *scene;
}

Scene timeOptimalPaper(double fraction) {
  Scene scene = paperScene();
  scene.arm.torqueLimit = kPaperTorqueLimit;
  scene.timing.profile = TimingProfile::TimeOptimal;
  scene.timing.torqueFraction = fraction;
  return scene;
}

/// max over rows and joints of |column group value| / limit.
double peakRatio(const Trace& trace, JointGroup group, double limit) {
  double peak = 0.0;
  for (int k = 0; k < trace.rows(); ++k)
    for (int i = 0; i < trace.links(); ++i) peak = std::max(peak, std::abs(trace.value(k, trace.column(group, i))) / limit);
  return peak;
}

}  // namespace

class TestMotorLimits : public QObject {
  Q_OBJECT
 private slots:
  void aRunOfEveryControllerRetimesOnce() {
    // Loading resolves T (one retiming); the four controllers' run then retimes once more,
    // for the feedforward table and every controller together.
    auto loaded = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper-motors.json");
    QVERIFY2(loaded, loaded.error().c_str());
    const Scene scene = *loaded;
    QVERIFY(scene.timing.profile == TimingProfile::TimeOptimal);
    for (const bool cached : {false, true}) {
      RunSceneCache cache;
      RunSceneOptions options;
      if (cached) options.cache = &cache;
      const long long before = retimeCount();
      auto runs = runScene(scene, kAllControllers, options);
      QVERIFY2(runs, runs.error().c_str());
      QCOMPARE(static_cast<int>(runs->runs.size()), 4);
      QCOMPARE(retimeCount() - before, 1LL);
      for (const SimulationRun& run : runs->runs) QCOMPARE(run.trace.rows(), controlSteps(scene) + 1);
    }
    // One controller alone: once too.
    const long long before = retimeCount();
    auto one = runScene(scene, ControllerType::Feedforward);
    QVERIFY2(one, one.error().c_str());
    QCOMPARE(retimeCount() - before, 1LL);
  }

  void appliedTorqueIsClampedOnBothPlants() {
    // The paper run peaks at 0.259 N·m: with 0.2 N·m motors it saturates.
    Scene scene = paperScene();
    scene.arm.torqueLimit = 0.2;
    scene.obstacles.clear();
    for (PlantType plant : kAllPlants) {
      RunSceneOptions options;
      options.plantType = plant;
      scene.simulation.dt = plant == PlantType::Box2d ? 0.002 : 0.005;
      const auto run = runScene(scene, ControllerType::Feedforward, options);
      QVERIFY2(run, run.error().c_str());
      const Trace& trace = run->trace;
      QVERIFY(trace.hasSaturationColumn());
      QCOMPARE(trace.header().back(), std::string("saturated"));
      QVERIFY(peakRatio(trace, JointGroup::Tau, 0.2) <= 1.0);
      int rows = 0;
      for (int k = 0; k < trace.rows(); ++k) {
        const double saturated = trace.value(k, trace.saturatedColumn());
        int atLimit = 0;
        for (int i = 0; i < trace.links(); ++i) atLimit += std::abs(trace.value(k, trace.column(JointGroup::Tau, i))) == 0.2;
        QCOMPARE(saturated, static_cast<double>(atLimit));
        rows += saturated > 0.0;
      }
      QVERIFY(rows > 0);
      QVERIFY(run->saturatedSteps && *run->saturatedSteps == rows);
      QVERIFY(run->maxTorqueRatio && *run->maxTorqueRatio > 1.0);
      QVERIFY2(run->stabilityNote.find("does not hold while torques are at their limits") != std::string::npos,
               run->stabilityNote.c_str());
    }
  }

  void sceneWithoutLimitKeepsItsColumns() {
    const auto run = simulate(paperScene(), ControllerType::Feedforward);
    QVERIFY2(run, run.error().c_str());
    QVERIFY(!run->trace.hasSaturationColumn());
    QCOMPARE(run->trace.header().back(), std::string("contact_links"));
    QVERIFY(!run->saturatedSteps && !run->maxTorqueRatio);
    QCOMPARE(run->duration, 8.0);
  }

  void timeOptimalFeedforwardStaysWithinTheFraction() {
    // Open loop applies τ_ff alone: at every control step |τ_ff,i| ≤ f·limit·(1 + slack), and the
    // run lasts the retimed T (shorter than the paper's 8 s).
    for (double f : {0.8, 1.0}) {
      const Scene scene = timeOptimalPaper(f);
      const auto retimed = retimeScene(scene);
      QVERIFY2(retimed, retimed.error().c_str());
      const auto run = simulate(scene, ControllerType::OpenLoop);
      QVERIFY2(run, run.error().c_str());
      QCOMPARE(run->duration, retimed->duration);
      QCOMPARE(run->steps, static_cast<int>(std::llround(retimed->duration / scene.simulation.dt)));
      const double peak = peakRatio(run->trace, JointGroup::TauFf, f * kPaperTorqueLimit);
      qInfo("f = %.1f: T = %.4f s, max |tau_ff| / (f limit) = %.7f", f, retimed->duration, peak);
      QVERIFY(peak <= 1.0 + kGridSlack);
      QVERIFY(peak > 0.99);  // the timing uses what it is given
      QVERIFY(retimed->duration < 8.0);
    }
  }

  void paperComparisonUnderSaturation() {
    // f = 0.8 leaves 20 % of the motors to feedback: feedforward and computed torque track
    // (max posture error < 1e-2 rad) without saturating; PD saturates and loses the path.
    // f = 1 leaves none: feedforward saturates and still tracks (< 5e-2 rad), computed torque
    // does not (diverges or leaves the path), PD still saturates.
    const std::array<ControllerType, 4> all = kAllControllers;
    for (double f : {0.8, 1.0}) {
      const auto runs = runScene(timeOptimalPaper(f), all);
      QVERIFY2(runs, runs.error().c_str());
      QCOMPARE(runs->runs.size(), std::size_t{4});
      auto of = [&](ControllerType type) -> const SimulationRun& {
        return *std::find_if(runs->runs.begin(), runs->runs.end(),
                             [&](const SimulationRun& r) { return r.controller == type; });
      };
      const SimulationRun& ff = of(ControllerType::Feedforward);
      const SimulationRun& pd = of(ControllerType::Pd);
      const SimulationRun& ct = of(ControllerType::ComputedTorque);
      for (const SimulationRun& run : runs->runs)
        qInfo("f = %.1f %s: status %s, max posture error %.3g rad, saturated steps %d, max torque ratio %.3g", f,
              std::string(toString(run.controller)).c_str(), std::string(toString(run.outcome.status)).c_str(),
              run.summary.maxPostureError, run.saturatedSteps.value_or(-1), run.maxTorqueRatio.value_or(-1));
      QVERIFY(*pd.saturatedSteps > 0);
      QVERIFY(pd.summary.maxPostureError > 0.1);
      if (f < 1.0) {
        QVERIFY(ff.outcome.status == RunStatus::Ok && ff.summary.maxPostureError < 1e-2 && *ff.saturatedSteps == 0);
        QVERIFY(ct.outcome.status == RunStatus::Ok && ct.summary.maxPostureError < 1e-2 && *ct.saturatedSteps == 0);
      } else {
        QVERIFY(ff.outcome.status == RunStatus::Ok && ff.summary.maxPostureError < 5e-2 && *ff.saturatedSteps > 0);
        QVERIFY(ct.outcome.status != RunStatus::Ok || ct.summary.maxPostureError > 0.1);
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestMotorLimits)
#include "test_motor_limits.moc"
