// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli output for scripts, the real binary: run --json and validate --json print one
// JSON object, summary.json carries its format and version, notes go to stderr, --quiet,
// --every / --trace-dt thin the trace, and trace numbers are the shortest round-trip decimals.
#include <QtTest>

#include <QProcess>
#include <QTemporaryDir>

#include <charconv>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QByteArray>;

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QByteArray>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

/// The paper scene with explicit Euler replaced by semi-implicit Euler: PD diverges there.
QString unstableScene(const QTemporaryDir& dir) {
  QFile original(paperScene());
  if (!original.open(QIODevice::ReadOnly)) return {};
  auto scene = nlohmann::json::parse(original.readAll().toStdString());
  scene["simulation"]["integrator"] = "semi-implicit-euler";
  const QString path = dir.filePath("unstable.json");
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(QByteArray::fromStdString(scene.dump()));
  return path;
}

QList<QByteArray> csvLines(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  QList<QByteArray> lines = file.readAll().split('\n');
  if (!lines.isEmpty() && lines.back().isEmpty()) lines.removeLast();
  return lines;
}

QByteArray fileBytes(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

class TestCliScriptOutput : public QObject {
  Q_OBJECT
 private slots:
  void runJsonIsTheSummaryAndNoTable() {
    QTemporaryDir dir;
    const Outcome run = runCli({"run", paperScene(), "--controller", "all", "--json", "--out", dir.path()});
    QVERIFY2(run.code == 0, run.err.constData());
    const auto document = nlohmann::json::parse(run.out.toStdString());  // throws unless one document
    QVERIFY(document.is_object());
    QCOMPARE(document.at("format").get<std::string>(), std::string("posturelab-summary"));
    QCOMPARE(document.at("version").get<int>(), 1);
    QCOMPARE(document.at("runs").size(), std::size_t{4});
    QVERIFY(!run.out.contains("max posture"));
    // The same bytes as the summary file of the same run.
    QCOMPARE(run.out, fileBytes(dir.filePath("summary.json")));
    QVERIFY(run.err.contains("pd: collision"));  // results' notes stay on stderr
  }

  void summaryFileHasFormatAndVersion() {
    QTemporaryDir dir;
    QCOMPARE(runCli({"run", paperScene(), "--out", dir.path()}).code, 0);
    const auto summary = nlohmann::json::parse(fileBytes(dir.filePath("summary.json")).toStdString());
    QCOMPARE(summary.at("format").get<std::string>(), std::string("posturelab-summary"));
    QCOMPARE(summary.at("version").get<int>(), 1);
    QCOMPARE(summary.begin().key(), std::string("format"));
  }

  void validateJson() {
    const Outcome good = runCli({"validate", "--json", paperScene()});
    QCOMPARE(good.code, 0);
    QVERIFY(good.err.isEmpty());
    QCOMPARE(good.out.count('\n'), 1);
    const auto document = nlohmann::json::parse(good.out.toStdString());
    QCOMPARE(document.at("valid").get<bool>(), true);
    QCOMPARE(document.at("links").get<int>(), 10);
    QCOMPARE(document.at("waypoints").get<int>(), 4);
    QCOMPARE(document.at("obstacles").get<int>(), 3);
    QCOMPARE(document.at("controller").get<std::string>(), std::string("feedforward"));
    QCOMPARE(document.at("kp").get<double>(), 4.0);
    QCOMPARE(document.at("dt").get<double>(), 0.005);

    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.json");
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"format": "posturelab-scene", "version": 1,
      "arm": {"links": 10, "link_length": 0.08, "link_mass": 0.3},
      "path": {"waypoints": [[0, 0, 0], [0.4, 0.5]]}})");
    file.close();
    const Outcome invalid = runCli({"validate", bad, "--json"});
    QCOMPARE(invalid.code, 2);
    const auto refusal = nlohmann::json::parse(invalid.out.toStdString());
    QCOMPARE(refusal.at("valid").get<bool>(), false);
    QVERIFY(refusal.at("error").get<std::string>().find("/path/waypoints/1") != std::string::npos);
    QCOMPARE(invalid.err.count('\n'), 1);
  }

  void notesGoToStderr() {
    QTemporaryDir dir;
    const QString scene = unstableScene(dir);
    QVERIFY(!scene.isEmpty());
    const Outcome table = runCli({"run", scene, "--controller", "pd"});
    QCOMPARE(table.code, 1);
    QVERIFY(!table.out.contains("note"));
    QVERIFY2(table.err.contains("note (pd): unstable"), table.err.constData());
    const Outcome json = runCli({"run", scene, "--controller", "pd", "--json"});
    QCOMPARE(json.code, 1);
    const auto document = nlohmann::json::parse(json.out.toStdString());
    QCOMPARE(document.at("runs")[0].at("status").get<std::string>(), std::string("diverged"));
  }

  void quietPrintsOnlyAFailure() {
    QTemporaryDir dir;
    const Outcome collision = runCli({"run", paperScene(), "--controller", "pd", "--quiet", "--out", dir.path()});
    QCOMPARE(collision.code, 0);
    QVERIFY(collision.out.isEmpty());
    QVERIFY2(collision.err.isEmpty(), collision.err.constData());
    QVERIFY(QFile::exists(dir.filePath("trace-pd.csv")));
    const Outcome diverged = runCli({"run", unstableScene(dir), "--controller", "pd", "--quiet"});
    QCOMPARE(diverged.code, 1);
    QVERIFY(diverged.out.isEmpty());
    QCOMPARE(diverged.err.count('\n'), 1);
    QVERIFY(diverged.err.contains("diverged"));
  }

  void everyAndTraceDtThinTheTrace() {
    QTemporaryDir dir;
    QCOMPARE(runCli({"run", paperScene(), "--out", dir.filePath("all")}).code, 0);
    QCOMPARE(runCli({"run", paperScene(), "--out", dir.filePath("every"), "--every", "10"}).code, 0);
    QCOMPARE(runCli({"run", paperScene(), "--out", dir.filePath("dt"), "--trace-dt=0.05"}).code, 0);
    const auto all = csvLines(dir.filePath("all/trace-feedforward.csv"));
    const auto every = csvLines(dir.filePath("every/trace-feedforward.csv"));
    QCOMPARE(all.size(), 1 + 1601);
    QCOMPARE(every.size(), 1 + 161);  // k = 0, 10, …, 1600
    QCOMPARE(every[0], all[0]);
    for (int r = 0; r < 161; ++r) QCOMPARE(every[1 + r], all[1 + 10 * r]);
    QCOMPARE(fileBytes(dir.filePath("dt/trace-feedforward.csv")),
             fileBytes(dir.filePath("every/trace-feedforward.csv")));
    // The summary is about the whole run, whatever the trace keeps.
    const auto summary = nlohmann::json::parse(fileBytes(dir.filePath("every/summary.json")).toStdString());
    QCOMPARE(summary.at("runs")[0].at("steps").get<int>(), 1600);

    for (const QStringList& bad : {QStringList{"--every", "0"}, QStringList{"--trace-dt", "0.007"},
                                   QStringList{"--every", "2", "--trace-dt", "0.01"}}) {
      const Outcome refused = runCli(QStringList{"run", paperScene(), "--out", dir.filePath("bad")} + bad);
      QCOMPARE(refused.code, 2);
      QCOMPARE(refused.err.count('\n'), 1);
      QVERIFY2(refused.err.contains(bad.front().toUtf8()) || refused.err.contains("--trace-dt"), refused.err.constData());
    }
    const Outcome withoutOut = runCli({"run", paperScene(), "--every", "2"});
    QCOMPARE(withoutOut.code, 2);
    QVERIFY(withoutOut.err.contains("--every needs --out"));
  }

  void traceNumbersAreShortestRoundTrip() {
    QTemporaryDir dir;
    QCOMPARE(runCli({"run", paperScene(), "--out", dir.path()}).code, 0);
    const auto lines = csvLines(dir.filePath("trace-feedforward.csv"));
    QVERIFY(lines.size() > 100);
    QVERIFY2(lines[2].startsWith("0.005,"), lines[2].left(40).constData());  // not 0.0050000000000000001
    int checked = 0;
    for (int r : {1, 2, 100, 800, static_cast<int>(lines.size()) - 1}) {
      for (const QByteArray& field : lines[r].split(',')) {
        const std::string text = field.toStdString();
        double value = 0.0;
        const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
        QVERIFY2(parsed.ec == std::errc() && parsed.ptr == text.data() + text.size(), text.c_str());
        char shortest[64];
        const auto written = std::to_chars(shortest, shortest + sizeof shortest, value);
        QCOMPARE(std::string(shortest, written.ptr), text);
        ++checked;
      }
    }
    QVERIFY(checked > 400);
  }
};

QTEST_APPLESS_MAIN(TestCliScriptOutput)
#include "test_cli_script_output.moc"
