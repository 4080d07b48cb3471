// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli retime, run as a user runs it: the written scene is time-optimal, validates
// and runs in its T (faster than the bang-bang of the same limits); an infeasible path exits 1
// naming z and the joint, bad input exits 2; nothing is written on failure.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "support/cli_process.hpp"

namespace {

using CliRun = posturelab::testing::ProcessOutcome<QByteArray>;
using Json = nlohmann::json;

CliRun runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QByteArray>(QString::fromUtf8(POSTURELAB_CLI_PATH), arguments, 120000);
}

QString scenePath(const char* file) { return QString::fromUtf8(POSTURELAB_SCENES_DIR) + "/" + file; }

Json readJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(path));
  return Json::parse(file.readAll().toStdString());
}

QString writeJson(const QTemporaryDir& dir, const char* name, const Json& document) {
  const QString path = dir.filePath(name);
  QFile file(path);
  const QByteArray text = QByteArray::fromStdString(document.dump(2));
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size()) qFatal("cannot write %s", name);
  return path;
}

}  // namespace

class TestCliRetime : public QObject {
  Q_OBJECT
 private slots:
  void writesTheTimeOptimalSceneAndItRuns() {
    QTemporaryDir dir;
    Json paper = readJson(scenePath("paper.json"));
    paper["arm"]["torque_limit"] = 0.3;
    paper["x-note"] = "kept";
    const QString in = writeJson(dir, "in.json", paper), out = dir.filePath("out.json");
    const CliRun run = runCli({"retime", in, "--torque-fraction", "0.8", "--grid", "1000", "--out", out});
    QVERIFY2(run.code == 0, run.err.constData());
    const Json printed = Json::parse(run.out.toStdString());
    const double T = printed.at("duration").get<double>();
    QVERIFY(T > 0.0 && T < printed.at("bang_bang_duration").get<double>());
    QCOMPARE(printed.at("grid").get<int>(), 1000);
    QVERIFY(!printed.at("limiting").empty());
    QCOMPARE(printed.at("limiting").at(0).at("joint").get<int>(), 1);
    QCOMPARE(printed.at("limiting").at(0).at("limit").get<std::string>(), std::string("torque"));
    const Json written = readJson(out);
    QCOMPARE(written.at("timing").at("profile").get<std::string>(), std::string("time-optimal"));
    QCOMPARE(written.at("timing").at("torque_fraction").get<double>(), 0.8);
    QCOMPARE(written.at("timing").at("duration").get<double>(), T);
    QCOMPARE(written.at("x-note").get<std::string>(), std::string("kept"));
    // The run of the written scene lasts T and never saturates the feedforward controller.
    const CliRun ran = runCli({"run", out, "--json"});
    QVERIFY2(ran.code == 0, ran.err.constData());
    const Json summary = Json::parse(ran.out.toStdString()).at("runs").at(0);
    QCOMPARE(summary.at("duration").get<double>(), T);
    QCOMPARE(summary.at("saturated_steps").get<int>(), 0);
    QVERIFY(summary.at("max_torque_ratio").get<double>() < 1.0);
  }

  void infeasiblePathExitsOneAndWritesNothing() {
    QTemporaryDir dir;
    Json paper = readJson(scenePath("paper.json"));
    paper["arm"]["torque_limit"] = 0.05;
    paper["arm"]["gravity"] = 9.81;
    const QString in = writeJson(dir, "in.json", paper), out = dir.filePath("out.json");
    const CliRun run = runCli({"retime", in, "--torque-fraction", "0.8", "--out", out});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("at z = 0 joint 1 needs") && run.err.contains("0.8 x 0.05 N*m is available"),
             run.err.constData());
    QVERIFY(!QFile::exists(out));
  }

  void badInputExitsTwoAndWritesNothing() {
    QTemporaryDir dir;
    const QString out = dir.filePath("out.json");
    // No torque limit to time the path within.
    CliRun run = runCli({"retime", scenePath("paper.json"), "--out", out});
    QCOMPARE(run.code, 2);
    QVERIFY2(run.err.contains("/arm/torque_limit"), run.err.constData());
    // A fraction outside (0, 1] and a grid below 2.
    run = runCli({"retime", scenePath("paper-motors.json"), "--torque-fraction", "1.5", "--out", out});
    QCOMPARE(run.code, 2);
    run = runCli({"retime", scenePath("paper-motors.json"), "--grid", "1", "--out", out});
    QCOMPARE(run.code, 2);
    QVERIFY(!QFile::exists(out));
  }
};

QTEST_GUILESS_MAIN(TestCliRetime)
#include "test_cli_retime.moc"
