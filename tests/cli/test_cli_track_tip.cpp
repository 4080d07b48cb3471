// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli track-tip, run as a user runs it: the tracked scene validates, runs, and its
// actual tip follows the drawn polyline under feedforward (far better than PD); refusals exit 1
// naming the point or segment and write nothing; bad files exit 2.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json.hpp"
#include "support/cli_process.hpp"

namespace {

using CliRun = posturelab::testing::ProcessOutcome<QByteArray>;

CliRun runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QByteArray>(QString::fromUtf8(POSTURELAB_CLI_PATH), arguments, 120000);
}

QString scenePath(const char* file) { return QString::fromUtf8(POSTURELAB_SCENES_DIR) + "/" + file; }

QString writeCsv(const QTemporaryDir& dir, const char* name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size()) qFatal("cannot write %s", name);
  return path;
}

double distanceToPolyline(double x, double y, const std::vector<std::array<double, 2>>& points) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double ax = points[i][0], ay = points[i][1], bx = points[i + 1][0], by = points[i + 1][1];
    const double dx = bx - ax, dy = by - ay;
    const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

/// Largest distance of the trace's actual tip (columns tip_x, tip_y) from the polyline [m].
double actualTipDeviation(const QString& tracePath, const std::vector<std::array<double, 2>>& points) {
  QFile file(tracePath);
  if (!file.open(QIODevice::ReadOnly)) qFatal("no trace %s", qPrintable(tracePath));
  const QList<QByteArray> header = file.readLine().trimmed().split(',');
  const qsizetype x = header.indexOf("tip_x"), y = header.indexOf("tip_y");
  if (x < 0 || y < 0) qFatal("no tip columns");
  double worst = 0.0;
  while (!file.atEnd()) {
    const QList<QByteArray> row = file.readLine().trimmed().split(',');
    worst = std::max(worst, distanceToPolyline(row[x].toDouble(), row[y].toDouble(), points));
  }
  return worst;
}

}  // namespace

class TestCliTrackTip : public QObject {
  Q_OBJECT
 private slots:
  void tracksTheGapOfTightPassageAndRunsIt() {
    QTemporaryDir dir;
    const std::vector<std::array<double, 2>> points{{0.22, 0.0}, {0.36, 0.0}, {0.46, 0.0}};
    const QString csv = writeCsv(dir, "gap.csv", "x,y\n0.22,0\n0.36,0\n0.46,0\n");
    const QString out = dir.filePath("tracked.json");
    const CliRun run = runCli({"track-tip", scenePath("tight-passage.json"), "--tip-path", csv, "--clearance",
                               "0.003", "--out", out});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(run.out.count('\n'), 1);
    const auto summary = nlohmann::json::parse(run.out.toStdString());
    for (const char* key : {"points", "waypoints", "min_clearance", "max_polyline_deviation", "alpha0_range", "plan_seconds"})
      QVERIFY2(summary.contains(key), key);
    QCOMPARE(summary.at("points").get<int>(), 3);
    QVERIFY(summary.at("min_clearance").get<double>() >= 0.003);
    QVERIFY(summary.at("max_polyline_deviation").get<double>() <= 0.002);
    QVERIFY(summary.at("alpha0_range")[0].get<double>() <= summary.at("alpha0_range")[1].get<double>());

    // The input scene with the path replaced: timing and controller kept; validates.
    const auto input = posturelab::loadSceneFile(scenePath("tight-passage.json").toStdString());
    const auto tracked = posturelab::loadSceneFile(out.toStdString());
    QVERIFY2(tracked.ok(), tracked.error().c_str());
    QCOMPARE(tracked->path.waypoints.size(), summary.at("waypoints").get<std::size_t>());
    QVERIFY(tracked->timing.profile == input->timing.profile);
    QCOMPARE(tracked->timing.duration, input->timing.duration);
    QVERIFY(tracked->controller.type == input->controller.type);
    QVERIFY(tracked->obstacles.size() == input->obstacles.size());
    QCOMPARE(runCli({"validate", out}).code, 0);

    // Run under every controller: the actual tip follows the polyline, feedforward far better than PD.
    const QString runs = dir.filePath("runs");
    const CliRun simulated = runCli({"run", out, "--controller", "all", "--out", runs});
    QVERIFY2(simulated.code == 0, simulated.err.constData());
    QFile summaryFile(runs + "/summary.json");
    QVERIFY(summaryFile.open(QIODevice::ReadOnly));
    const auto runSummary = nlohmann::json::parse(summaryFile.readAll().toStdString());
    double feedforward = -1.0, pd = -1.0;
    for (const auto& r : runSummary.at("runs")) {
      QCOMPARE(r.at("status").get<std::string>(), std::string("ok"));
      if (r.at("controller") == "feedforward") feedforward = r.at("max_tip_error").get<double>();
      if (r.at("controller") == "pd") pd = r.at("max_tip_error").get<double>();
    }
    qInfo("tight passage: max tip error feedforward %.3g m, pd %.3g m", feedforward, pd);
    QVERIFY(feedforward >= 0.0 && feedforward < 1e-3);
    QVERIFY(feedforward < 0.2 * pd);
    const double deviation = actualTipDeviation(runs + "/trace-feedforward.csv", points);
    qInfo("tight passage: actual feedforward tip within %.3g m of the polyline", deviation);
    QVERIFY(deviation <= 0.002 + feedforward);
  }

  void refusalsNameThePointAndWriteNothing() {
    QTemporaryDir dir;
    const QString out = dir.filePath("never.json");
    const QString far = writeCsv(dir, "far.csv", "x,y\n0.4,0.1\n0.5,0.1\n0.9,0\n");
    const CliRun unreachable = runCli({"track-tip", scenePath("paper.json"), "--tip-path", far, "--out", out});
    QCOMPARE(unreachable.code, 1);
    QVERIFY2(unreachable.err.contains("point 3") && unreachable.err.contains("outside the reach"),
             unreachable.err.constData());
    QCOMPARE(unreachable.err.count('\n'), 1);
    QVERIFY(unreachable.out.isEmpty());
    QVERIFY(!QFile::exists(out));

    // Segment 2 runs through the upper jaw.
    const QString jaw = writeCsv(dir, "jaw.csv", "x,y\n0.25,0.2\n0.36,0.15\n0.36,-0.15\n");
    const CliRun blocked = runCli({"track-tip", scenePath("tight-passage.json"), "--tip-path", jaw, "--out", out});
    QCOMPARE(blocked.code, 1);
    QVERIFY2(blocked.err.contains("segment 2"), blocked.err.constData());
    QVERIFY(!QFile::exists(out));
  }

  void badInputExitsTwo() {
    QTemporaryDir dir;
    const QString out = dir.filePath("never.json");
    const QString header = writeCsv(dir, "header.csv", "u,v\n0.4,0.1\n0.5,0.1\n");
    const CliRun badHeader = runCli({"track-tip", scenePath("paper.json"), "--tip-path", header, "--out", out});
    QCOMPARE(badHeader.code, 2);
    QVERIFY2(badHeader.err.contains("line 1"), badHeader.err.constData());
    const QString good = writeCsv(dir, "good.csv", "x,y\n0.4,0.1\n0.5,0.1\n");
    QCOMPARE(runCli({"track-tip", scenePath("paper.json"), "--tip-path", good}).code, 2);
    QCOMPARE(runCli({"track-tip", scenePath("paper.json"), "--tip-path", good, "--out", out, "--samples", "1"}).code, 2);
    QCOMPARE(runCli({"track-tip", scenePath("paper.json"), "--tip-path", good, "--out", out, "--clearance", "-1"}).code, 2);
    QVERIFY(!QFile::exists(out));
  }
};

QTEST_APPLESS_MAIN(TestCliTrackTip)
#include "test_cli_track_tip.moc"
