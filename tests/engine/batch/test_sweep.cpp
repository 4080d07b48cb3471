// SPDX-License-Identifier: GPL-3.0-or-later
// Parameter sweeps: value specs, grid order and shards, validation by pointer, the runner
// (same rows whatever the number of workers, a diverged run is a row), the table and the merge.
#include <QtTest>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/batch/sweep_runner.hpp"
#include "posturelab/batch/sweep_spec.hpp"
#include "posturelab/batch/sweep_table.hpp"
#include "posturelab/run/run_scene.hpp"

using namespace posturelab;

namespace {

std::vector<std::string> labels(const SweepAxis& axis) {
  std::vector<std::string> result;
  for (const auto& value : axis.values) result.push_back(value.label);
  return result;
}

SweepAxis axis(const std::string& text) {
  auto parsed = parseSweepAxis(text);
  if (!parsed) throw std::runtime_error(parsed.error());
  return *parsed;
}

/// A small, fast scene: the paper arm with 4 links over 0.5 s.
Scene smallScene() {
  Scene scene = Scene::paperDefaults();
  scene.arm.definition.links.resize(4);
  scene.timing.duration = 0.5;
  scene.obstacles.clear();
  return scene;
}

SweepGrid grid(const Scene& scene, std::vector<SweepAxis> axes, std::vector<ControllerType> controllers) {
  SweepDefinition definition;
  definition.base = scene;
  definition.sceneLabel = "small";
  definition.axes = std::move(axes);
  definition.controllers = std::move(controllers);
  auto made = SweepGrid::create(std::move(definition));
  if (!made) throw std::runtime_error(made.error());
  return std::move(made.value());
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void writeFile(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

/// Writes shard K of N of the grid into `directory` (the rows as the runner gives them).
void writeShard(const SweepGrid& g, const SweepShard& shard, const std::filesystem::path& directory) {
  SweepRunOptions options;
  options.shard = shard;
  options.jobs = 1;
  auto result = runSweep(g, options);
  if (!result) throw std::runtime_error(result.error());
  writeFile(directory / sweepTableName(shard), sweepTableCsv(g, result->rows));
  writeFile(directory / sweepInfoName(shard), sweepInfoJson(g, shard));
}

/// The table without its sim_seconds column (wall time differs from run to run).
std::string withoutSimSeconds(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, out;
  while (std::getline(lines, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace

class TestSweep : public QObject {
  Q_OBJECT
 private slots:
  void rangesIncludeBothEnds() {
    const SweepAxis kp = axis("/controller/kp=1:8:16");
    QCOMPARE(kp.pointer, std::string("/controller/kp"));
    QCOMPARE(static_cast<int>(kp.values.size()), 16);
    QCOMPARE(kp.values.front().json, std::string("1"));
    QCOMPARE(kp.values.back().json, std::string("8"));
    QCOMPARE(kp.values[1].label, std::string("1.4666666666666668"));  // 1 + 7·(1/15), shortest round-trip text
    const SweepAxis log = axis("/controller/kv=0.001:1:4:log");
    QCOMPARE(static_cast<int>(log.values.size()), 4);
    QCOMPARE(log.values.front().label, std::string("0.001"));  // both ends exactly
    QCOMPARE(log.values.back().json, std::string("1"));
    QVERIFY(std::abs(std::stod(log.values[1].label) / 0.01 - 1.0) < 1e-15);  // ratio 10 each step
    QVERIFY(std::abs(std::stod(log.values[2].label) / 0.1 - 1.0) < 1e-15);
  }

  void listsTakeNumbersAndNames() {
    const SweepAxis integrators = axis("/simulation/integrator=euler,rk4");
    QCOMPARE(integrators.values[0].json, std::string("\"euler\""));
    QVERIFY(labels(integrators) == (std::vector<std::string>{"euler", "rk4"}));
    const SweepAxis links = axis("/arm/links=5,10,2e1");
    QCOMPARE(links.values[2].json, std::string("20"));
    const SweepAxis dt = axis("/simulation/dt=0.005,1e-3");
    QCOMPARE(dt.values[1].json, std::string("0.001"));
    QCOMPARE(axis("/x=true").values[0].json, std::string("true"));
  }

  void badSpecsAreRefusedNamingThem_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("reason");
    QTest::newRow("no =") << "/controller/kp" << "expected POINTER=SPEC";
    QTest::newRow("no slash") << "controller/kp=1" << "starting with '/'";
    QTest::newRow("bad escape") << "/a~2=1" << "not a valid JSON pointer";
    QTest::newRow("two parts") << "/controller/kp=1:8" << "expected a:b:n";
    QTest::newRow("count") << "/controller/kp=1:8:2.5" << "range count";
    QTest::newRow("zero count") << "/controller/kp=1:8:0" << "range count";
    QTest::newRow("log of 0") << "/controller/kp=0:8:3:log" << "a > 0 and b > 0";
    QTest::newRow("not log") << "/controller/kp=1:8:3:lin" << "expected 'log'";
    QTest::newRow("nan") << "/controller/kp=nan:1:2" << "not a finite number";
    QTest::newRow("empty item") << "/controller/kp=1,,2" << "empty value";
    QTest::newRow("nothing") << "/controller/kp=" << "no values";
  }
  void badSpecsAreRefusedNamingThem() {
    QFETCH(QString, text);
    QFETCH(QString, reason);
    const auto parsed = parseSweepAxis(text.toStdString());
    QVERIFY(!parsed);
    QVERIFY2(parsed.error().find(reason.toStdString()) != std::string::npos, parsed.error().c_str());
  }

  void gridOrderIsFirstAxisSlowestControllersFastest() {
    const SweepGrid g = grid(smallScene(), {axis("/controller/kp=1,2,3"), axis("/controller/kv=0.01,0.02")},
                             {ControllerType::Pd, ControllerType::Feedforward});
    QCOMPARE(g.points(), 6LL);
    QCOMPARE(g.runs(), 12LL);
    QVERIFY(g.valueLabels(g.pointOfRun(0)) == (std::vector<std::string>{"1", "0.01"}));
    QVERIFY(g.valueLabels(g.pointOfRun(3)) == (std::vector<std::string>{"1", "0.02"}));
    QVERIFY(g.valueLabels(g.pointOfRun(4)) == (std::vector<std::string>{"2", "0.01"}));
    QVERIFY(g.valueLabels(g.pointOfRun(11)) == (std::vector<std::string>{"3", "0.02"}));
    QVERIFY(g.controllerOfRun(4) == ControllerType::Pd);
    QVERIFY(g.controllerOfRun(5) == ControllerType::Feedforward);
    const auto scene = g.sceneAt(g.pointOfRun(11));
    QVERIFY(scene);
    QCOMPARE(std::get<double>(scene->controller.kp), 3.0);
    QCOMPARE(std::get<double>(scene->controller.kv), 0.02);
    QVERIFY(g.shardRuns({2, 5}) == (std::vector<long long>{1, 6, 11}));
    QVERIFY(g.shardRuns({5, 5}) == (std::vector<long long>{4, 9}));
  }

  void everyPointIsValidatedWithItsPointer() {
    SweepDefinition definition;
    definition.base = smallScene();
    definition.controllers = {ControllerType::Pd};
    definition.axes = {axis("/simulation/dt=0.005,-0.001")};
    auto refused = SweepGrid::create(definition);
    QVERIFY(!refused);
    QVERIFY2(refused.error().find("/simulation/dt = -0.001): /simulation/dt: ") != std::string::npos,
             refused.error().c_str());
    definition.axes = {axis("/controller/kpp=1,2")};
    refused = SweepGrid::create(definition);
    QVERIFY(!refused);
    QVERIFY2(refused.error().find("/controller/kpp: not a key") != std::string::npos, refused.error().c_str());
    definition.axes = {axis("/simulation/integrator=euler,leapfrog")};
    refused = SweepGrid::create(definition);
    QVERIFY(!refused);
    QVERIFY2(refused.error().find("unknown integrator 'leapfrog'") != std::string::npos, refused.error().c_str());
    // More links than the gains have entries: the per-joint kp array no longer fits.
    definition.base.scene.controller.kp = std::vector<double>(4, 4.0);
    definition.axes = {axis("/arm/links=4,5")};
    refused = SweepGrid::create(definition);
    QVERIFY(!refused);
    QVERIFY2(refused.error().find("/controller/kp") != std::string::npos, refused.error().c_str());
    // Optional keys that the file did not write can be swept.
    definition.base.scene.controller.kp = 4.0;
    definition.axes = {axis("/plant_model/mass_scale=1,1.5"), axis("/arm/width=0.01,0.02")};
    QVERIFY(SweepGrid::create(definition));
    definition.axes = {axis("/controller/kp=1"), axis("/controller/kp=2")};
    QVERIFY(!SweepGrid::create(definition));
  }

  void fingerprintNamesTheSweep() {
    const Scene scene = smallScene();
    const auto a = grid(scene, {axis("/controller/kp=1,2")}, {ControllerType::Pd});
    const auto b = grid(scene, {axis("/controller/kp=1,2")}, {ControllerType::Pd});
    const auto c = grid(scene, {axis("/controller/kp=1,3")}, {ControllerType::Pd});
    const auto d = grid(scene, {axis("/controller/kp=1,2")}, {ControllerType::Feedforward});
    Scene other = scene;
    other.timing.duration = 0.6;
    const auto e = grid(other, {axis("/controller/kp=1,2")}, {ControllerType::Pd});
    QCOMPARE(a.fingerprint(), b.fingerprint());
    QVERIFY(a.fingerprint() != c.fingerprint());
    QVERIFY(a.fingerprint() != d.fingerprint());
    QVERIFY(a.fingerprint() != e.fingerprint());
    QCOMPARE(static_cast<int>(a.fingerprint().size()), 16);
  }

  void rowsAreTheRunsAndDoNotDependOnWorkers() {
    const Scene scene = smallScene();
    const SweepGrid g = grid(scene, {axis("/controller/kp=2:6:3")},
                             {ControllerType::OpenLoop, ControllerType::Pd, ControllerType::Feedforward,
                              ControllerType::ComputedTorque});
    SweepRunOptions one;
    one.jobs = 1;
    SweepRunOptions three;
    three.jobs = 3;
    const auto a = runSweep(g, one);
    const auto b = runSweep(g, three);
    QVERIFY(a && b);
    QCOMPARE(static_cast<int>(a->rows.size()), 12);
    QCOMPARE(withoutSimSeconds(sweepTableCsv(g, a->rows)), withoutSimSeconds(sweepTableCsv(g, b->rows)));
    // Row 7 is kp = 4 (point 1) under feedforward: the run of that scene.
    Scene kp4 = scene;
    kp4.controller.kp = 4.0;
    const auto run = runScene(kp4, ControllerType::Feedforward);
    QVERIFY(run);
    const SweepRow& row = a->rows[6];
    QCOMPARE(row.run, 6LL);
    QVERIFY(row.controller == ControllerType::Feedforward);
    QCOMPARE(row.summary.maxPostureError, run->summary.maxPostureError);
    QCOMPARE(row.summary.rmsTipError, run->summary.rmsTipError);
    QVERIFY(row.spectralRadius == run->spectralRadius);
    QCOMPARE(row.steps, run->steps);
  }

  void rowsAreTheSameWhetherTheTracesAreKeptOrNot() {
    // Without onRun every run streams into a sink that keeps no rows; with one it keeps its
    // trace. The paper scene's obstacles make some runs collide (contact columns) and PD under
    // semi-implicit Euler diverges: every row must be the same bits either way.
    Scene scene = Scene::paperDefaults();
    scene.timing.duration = 2.0;
    const SweepGrid g = grid(scene, {axis("/simulation/integrator=euler,semi-implicit-euler"), axis("/controller/kp=3:4:2")},
                             {ControllerType::OpenLoop, ControllerType::Pd, ControllerType::Feedforward});
    SweepRunOptions discarding;
    discarding.jobs = 1;
    SweepRunOptions keeping = discarding;
    std::atomic<int> fullTraces{0};
    keeping.onRun = [&fullTraces](long long, const SimulationRun& run) -> Result<std::monostate> {
      if (run.trace.rows() == run.steps + 1 || run.outcome.status != RunStatus::Ok) ++fullTraces;
      return std::monostate{};
    };
    const auto a = runSweep(g, discarding);
    const auto b = runSweep(g, keeping);
    QVERIFY2(a && b, a ? (b ? "" : b.error().c_str()) : a.error().c_str());
    QCOMPARE(static_cast<int>(a->rows.size()), 12);
    QCOMPARE(fullTraces.load(), 12);
    QCOMPARE(withoutSimSeconds(sweepTableCsv(g, a->rows)), withoutSimSeconds(sweepTableCsv(g, b->rows)));
    const std::string csv = sweepTableCsv(g, a->rows);
    QVERIFY2(csv.find(",diverged,") != std::string::npos, csv.c_str());
    for (std::size_t r = 0; r < a->rows.size(); ++r) {
      QVERIFY(a->rows[r].spectralRadius == b->rows[r].spectralRadius);
      QCOMPARE(a->rows[r].summary.maxContactForce, b->rows[r].summary.maxContactForce);
      QCOMPARE(a->rows[r].summary.maxPostureError, b->rows[r].summary.maxPostureError);
    }
  }

  void divergedAndCollidingRunsAreRows() {
    Scene scene = Scene::paperDefaults();  // its obstacles: some runs touch one
    scene.timing.duration = 2.0;
    const SweepGrid g = grid(scene, {axis("/simulation/integrator=euler,semi-implicit-euler")},
                             {ControllerType::OpenLoop, ControllerType::Pd});
    const auto result = runSweep(g);
    QVERIFY2(result, result ? "" : result.error().c_str());
    QCOMPARE(static_cast<int>(result->rows.size()), 4);
    QVERIFY(result->rows[3].status == RunStatus::Diverged);  // PD, semi-implicit at 5 ms
    const std::string csv = sweepTableCsv(g, result->rows);
    QVERIFY2(csv.find(",pd,rigid,diverged,") != std::string::npos, csv.c_str());
  }

  void progressAndCancel() {
    const SweepGrid g = grid(smallScene(), {axis("/controller/kp=1:10:40")}, {ControllerType::Pd});
    std::atomic<bool> cancel{false};
    long long lastDone = -1, lastTotal = -1;
    SweepRunOptions options;
    options.jobs = 2;
    options.control.cancel = &cancel;
    options.progressSeconds = 0.01;
    options.onRun = [&](long long, const SimulationRun&) -> Result<std::monostate> {
      cancel = true;  // stop after the first runs
      return std::monostate{};
    };
    options.control.progress = [&](long long done, long long total) {
      lastDone = done;
      lastTotal = total;
    };
    const auto result = runSweep(g, options);
    QVERIFY(result);
    QVERIFY(result->cancelled);
    QCOMPARE(lastTotal, 40LL);
    QVERIFY(lastDone >= 1 && lastDone < 40);
    QCOMPARE(static_cast<long long>(result->rows.size()), lastDone);
  }

  void onRunFailureStopsTheSweep() {
    const SweepGrid g = grid(smallScene(), {axis("/controller/kp=1:10:10")}, {ControllerType::Pd});
    SweepRunOptions options;
    options.onRun = [](long long run, const SimulationRun&) -> Result<std::monostate> {
      if (run == 3) return fail("trace-3.csv: disk full");
      return std::monostate{};
    };
    const auto result = runSweep(g, options);
    QVERIFY(!result);
    QCOMPARE(result.error(), std::string("trace-3.csv: disk full"));
  }

  void shardParsing() {
    QVERIFY(*parseSweepShard("3/8") == (SweepShard{3, 8}));
    for (const char* bad : {"0/8", "9/8", "3", "3/0", "a/b", "3/8/1", "-1/2"}) QVERIFY2(!parseSweepShard(bad), bad);
  }

  void csvQuotesWhatNeedsIt() {
    const auto fields = splitCsvLine(R"(1,"a,b","say ""hi""",)");
    QVERIFY(fields);
    QVERIFY(*fields == (std::vector<std::string>{"1", "a,b", "say \"hi\"", ""}));
    QVERIFY(!splitCsvLine("\"open"));
  }

  void mergeEqualsTheWholeSweep() {
    const QTemporaryDir temporary;
    const std::filesystem::path dir = temporary.path().toStdString();
    const SweepGrid g = grid(smallScene(), {axis("/controller/kp=1:4:4"), axis("/controller/kv=0.01,0.03")},
                             {ControllerType::Pd, ControllerType::Feedforward});
    for (int k = 1; k <= 3; ++k) writeShard(g, {k, 3}, dir);
    const auto merged = mergeSweepShards(dir.string());
    QVERIFY2(merged, merged ? "" : merged.error().c_str());
    QCOMPARE(merged->shards, 3);
    QCOMPARE(merged->rows, 16LL);
    const auto whole = runSweep(g);
    QVERIFY(whole);
    QCOMPARE(withoutSimSeconds(readFile(dir / "sweep.csv")), withoutSimSeconds(sweepTableCsv(g, whole->rows)));
    const auto info = nlohmann::json::parse(readFile(dir / "sweep.json"));
    QCOMPARE(info["shards"].get<int>(), 1);
    QCOMPARE(info["fingerprint"].get<std::string>(), g.fingerprint());
  }

  void mergeRefusesBadShardsByName() {
    const SweepGrid g = grid(smallScene(), {axis("/controller/kp=1:4:4")}, {ControllerType::Pd});
    const SweepGrid other = grid(smallScene(), {axis("/controller/kp=1:5:4")}, {ControllerType::Pd});
    const auto expectRefusal = [](const std::filesystem::path& dir, const std::string& words) {
      const auto merged = mergeSweepShards(dir.string());
      QVERIFY(!merged);
      QVERIFY2(merged.error().find(words) != std::string::npos, merged.error().c_str());
      QVERIFY(!std::filesystem::exists(dir / "sweep.csv"));
    };
    {  // missing
      const QTemporaryDir temporary;
      const std::filesystem::path dir = temporary.path().toStdString();
      writeShard(g, {1, 3}, dir);
      writeShard(g, {3, 3}, dir);
      expectRefusal(dir, "sweep-2-of-3.csv: missing");
    }
    {  // of another sweep
      const QTemporaryDir temporary;
      const std::filesystem::path dir = temporary.path().toStdString();
      writeShard(g, {1, 2}, dir);
      writeShard(other, {2, 2}, dir);
      expectRefusal(dir, "sweep-2-of-2.csv: a different sweep than sweep-1-of-2.csv");
    }
    {  // different N
      const QTemporaryDir temporary;
      const std::filesystem::path dir = temporary.path().toStdString();
      writeShard(g, {1, 2}, dir);
      writeShard(g, {2, 2}, dir);
      writeShard(g, {1, 3}, dir);
      expectRefusal(dir, "shards of different sweeps");
    }
    {  // duplicated: shard 1's files copied over shard 2's name
      const QTemporaryDir temporary;
      const std::filesystem::path dir = temporary.path().toStdString();
      writeShard(g, {1, 2}, dir);
      std::filesystem::copy_file(dir / "sweep-1-of-2.csv", dir / "sweep-2-of-2.csv");
      std::filesystem::copy_file(dir / "sweep-1-of-2.json", dir / "sweep-2-of-2.json");
      expectRefusal(dir, "sweep-2-of-2.csv: its .json describes shard 1 of 2");
      writeFile(dir / "sweep-2-of-2.json", sweepInfoJson(g, {2, 2}));
      expectRefusal(dir, "sweep-2-of-2.csv: holds run 0, which belongs to shard 1 of 2");
    }
    {  // unfinished shard: a row missing
      const QTemporaryDir temporary;
      const std::filesystem::path dir = temporary.path().toStdString();
      writeShard(g, {1, 2}, dir);
      writeShard(g, {2, 2}, dir);
      std::string text = readFile(dir / "sweep-2-of-2.csv");
      text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
      writeFile(dir / "sweep-2-of-2.csv", text);
      expectRefusal(dir, "sweep-2-of-2.csv: run 3 is missing");
    }
    {  // no .json beside a shard
      const QTemporaryDir temporary;
      const std::filesystem::path dir = temporary.path().toStdString();
      writeShard(g, {1, 2}, dir);
      writeShard(g, {2, 2}, dir);
      std::filesystem::remove(dir / "sweep-2-of-2.json");
      expectRefusal(dir, "sweep-2-of-2.json: missing");
    }
    {  // nothing to merge
      const QTemporaryDir temporary;
      expectRefusal(temporary.path().toStdString(), "no shard tables");
    }
  }
};

QTEST_APPLESS_MAIN(TestSweep)
#include "test_sweep.moc"
