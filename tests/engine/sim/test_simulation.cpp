// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's result (Fig. 7) on scenes/paper.json, every example scene, divergence reports,
// determinism, cancellation and a plant that differs from the controller's model.
#include <QtTest/QtTest>

#include <QDir>

#include <atomic>
#include <cmath>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/batch/sweep_spec.hpp"
#include "posturelab/sim/simulation.hpp"
#include "support/scene_files.hpp"

using namespace posturelab;

static QString statusName(RunStatus status) { return QString::fromUtf8(toString(status).data()); }

namespace {

Scene paperScene() { return testing::sceneFile("paper.json"); }

SimulationRun run(const Scene& scene, ControllerType controller, const SimulationOptions& options = {}) {
  auto result = simulate(scene, controller, options);
  if (!result) qFatal("simulate: %s", result.error().c_str());
  return std::move(result.value());
}

bool allFinite(const Trace& trace) {
  for (int k = 0; k < trace.rows(); ++k)
    for (int c = 0; c < trace.columns(); ++c)
      if (!std::isfinite(trace.value(k, c))) return false;
  return true;
}

}  // namespace

class TestSimulation : public QObject {
  Q_OBJECT

 private slots:
  void paperResult() {
    // Fig. 7: open loop ≫ PD ≫ feedforward; the paper gives no numbers, so "≫" is read as a
    // factor of 2 between open loop and PD and of 5 between PD and feedforward.
    constexpr double kOpenLoopOverPd = 2.0;
    constexpr double kPdOverFeedforward = 5.0;
    const Scene scene = paperScene();
    const SimulationRun open = run(scene, ControllerType::OpenLoop);
    const SimulationRun pd = run(scene, ControllerType::Pd);
    const SimulationRun ff = run(scene, ControllerType::Feedforward);
    const SimulationRun ct = run(scene, ControllerType::ComputedTorque);
    qInfo("paper scene, max posture error [rad]: open-loop %.6g, pd %.6g, feedforward %.6g, computed-torque %.6g",
          open.summary.maxPostureError, pd.summary.maxPostureError, ff.summary.maxPostureError,
          ct.summary.maxPostureError);
    for (const SimulationRun* r : {&open, &pd, &ff, &ct}) {
      QCOMPARE(statusName(r->outcome.status), statusName(RunStatus::Ok));
      QCOMPARE(r->steps, 1600);
      QCOMPARE(r->trace.rows(), 1601);
      QCOMPARE(r->trace.value(1600, kColT), 8.0);
    }
    QVERIFY(open.summary.maxPostureError > kOpenLoopOverPd * pd.summary.maxPostureError);
    QVERIFY(pd.summary.maxPostureError > kPdOverFeedforward * ff.summary.maxPostureError);
  }

  void everyExampleSceneRuns() {
    const QDir folder(POSTURELAB_SCENES_DIR);
    const QStringList files = folder.entryList({"*.json"}, QDir::Files);
    QVERIFY(!files.isEmpty());
    for (const QString& file : files) {
      auto scene = loadSceneFile(folder.filePath(file).toStdString());
      QVERIFY2(scene.ok(), scene.error().c_str());
      SimulationOptions options;
      options.plantType = PlantType::Rigid;
      auto result = simulate(*scene, scene->controller.type, options);
      QVERIFY2(result.ok(), result.error().c_str());
      qInfo("%s: %s, max posture error %.3g, rho %.6f", qPrintable(file),
            std::string(toString(result->outcome.status)).c_str(), result->summary.maxPostureError,
            result->spectralRadius.value_or(-1.0));
      QVERIFY2(result->outcome.status != RunStatus::Diverged, qPrintable(file));
      QVERIFY(allFinite(result->trace));
    }
  }

  void divergenceIsReported() {
    Scene scene = paperScene();
    scene.simulation.integrator = IntegratorType::SemiImplicitEuler;
    const SimulationRun r = run(scene, ControllerType::Pd);
    QCOMPARE(statusName(r.outcome.status), statusName(RunStatus::Diverged));
    QVERIFY(r.outcome.step > 0 && r.outcome.step < 1600);
    QCOMPARE(r.steps, r.outcome.step);
    QCOMPARE(r.trace.rows(), r.outcome.step);
    QCOMPARE(r.outcome.time, r.outcome.step * scene.simulation.dt);
    QVERIFY(r.outcome.joint >= 1 && r.outcome.joint <= scene.links());
    QVERIFY(r.outcome.message.find("step " + std::to_string(r.outcome.step)) != std::string::npos);
    QVERIFY(r.outcome.hint.find("dt") != std::string::npos);
    QVERIFY(!r.stabilityNote.empty());
    QVERIFY(allFinite(r.trace));
    qInfo("%s; %s", r.outcome.message.c_str(), r.outcome.hint.c_str());
  }

  void runsAreDeterministic() {
    const Scene scene = paperScene();
    const SimulationRun a = run(scene, ControllerType::Feedforward);
    const SimulationRun b = run(scene, ControllerType::Feedforward);
    QCOMPARE(a.trace.rows(), b.trace.rows());
    for (int k = 0; k < a.trace.rows(); ++k)
      QVERIFY(std::memcmp(a.trace.row(k), b.trace.row(k), sizeof(double) * a.trace.columns()) == 0);
  }

  void cancellationStopsTheRun() {
    const Scene scene = paperScene();
    std::atomic<bool> cancel{false};
    SimulationOptions options;
    options.control.cancel = &cancel;
    int calls = 0;
    options.control.progress = [&](long long step, long long) {
      ++calls;
      if (step >= 512) cancel = true;
    };
    const SimulationRun r = run(scene, ControllerType::Feedforward, options);
    QCOMPARE(statusName(r.outcome.status), statusName(RunStatus::Cancelled));
    QCOMPARE(r.outcome.step, 513);
    QCOMPARE(r.trace.rows(), 513);
    QVERIFY(calls >= 3);
    cancel = true;
    const SimulationRun none = run(scene, ControllerType::Feedforward, options);
    QCOMPARE(statusName(none.outcome.status), statusName(RunStatus::Cancelled));
    QCOMPARE(none.trace.rows(), 0);
    // The set-up's stability samples along the path (seconds at many substeps) stop too.
    QVERIFY(!none.pathStability);
    cancel = false;
    options.control.progress = nullptr;
    QVERIFY(run(scene, ControllerType::Feedforward, options).pathStability.has_value());
  }

  void heavierPlantDegradesFeedforward() {
    // τ_ff is computed for the model; a plant 50 % heavier with a payload is tracked worse.
    constexpr double kDegradation = 3.0;
    Scene scene = paperScene();
    const double nominal = run(scene, ControllerType::Feedforward).summary.maxPostureError;
    scene.plantModel.massScale = 1.5;
    scene.plantModel.tipPayload = 0.1;
    const SimulationRun heavy = run(scene, ControllerType::Feedforward);
    qInfo("feedforward max posture error: model plant %.3g, heavier plant %.3g", nominal,
          heavy.summary.maxPostureError);
    QCOMPARE(statusName(heavy.outcome.status), statusName(RunStatus::Ok));
    QVERIFY(heavy.summary.maxPostureError > kDegradation * nominal);
  }

  void summaryMatchesTheTrace() {
    const Scene scene = paperScene();
    const SimulationRun r = run(scene, ControllerType::Pd);
    double maxError = 0.0, maxTau = 0.0;
    for (int k = 0; k < r.trace.rows(); ++k) {
      maxError = std::max(maxError, r.trace.value(k, kColPostureError));
      for (int i = 0; i < r.trace.links(); ++i)
        maxTau = std::max(maxTau, std::abs(r.trace.value(k, r.trace.column(JointGroup::Tau, i))));
      QCOMPARE_EQ(r.trace.value(k, r.trace.column(JointGroup::TauFf, 0)), 0.0);  // PD: no τ_ff
    }
    QCOMPARE(r.summary.maxPostureError, maxError);
    QCOMPARE(r.summary.maxAbsTorque, maxTau);
    QVERIFY(r.simSeconds > 0.0);
  }

  void streamedRunTimePrintsWithoutRoundingNoise() {
    // summary.json's sim_seconds of a streamed run (`run --out`) once read 0.0008022580000000001:
    // the sink's time, a double, was subtracted from the loop's. It is whole nanoseconds now,
    // so its shortest text is that of n / 1e9 (0.000802258). Five runs: one may round luckily.
    struct DroppingSink final : TraceSink {
      void write(const Trace& /*block*/, int /*firstRow*/) override {}
    } sink;
    SimulationOptions options;
    options.traceSink = &sink;
    for (int k = 0; k < 5; ++k) {
      const SimulationRun r = run(paperScene(), ControllerType::Feedforward, options);
      QVERIFY(r.simSeconds > 0.0);
      const double nanoseconds = std::round(r.simSeconds * 1e9);
      QCOMPARE(QString::fromStdString(shortestNumberText(r.simSeconds)),
               QString::fromStdString(shortestNumberText(nanoseconds / 1e9)));
    }
  }
};

QTEST_APPLESS_MAIN(TestSimulation)
#include "test_simulation.moc"
