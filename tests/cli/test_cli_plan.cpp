// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli plan, run as a user runs it: a planned scene file that validates, the same
// waypoints for the same seed in two processes, and one-line refusals.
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

}  // namespace

class TestCliPlan : public QObject {
  Q_OBJECT
 private slots:
  void writesAPlannedSceneThatValidates() {
    QTemporaryDir dir;
    const QString out = dir.filePath("planned.json");
    const CliRun run = runCli({"plan", scenePath("paper.json"), "--goal-tip", "0.45", "0.35", "--seed", "5",
                               "--out", out});
    QVERIFY2(run.code == 0, run.err.constData());
    const auto summary = nlohmann::json::parse(run.out.toStdString());
    QVERIFY(summary.at("waypoints").size() >= 2);
    QVERIFY(summary.at("min_clearance").get<double>() > 0.0);
    const auto planned = posturelab::loadSceneFile(out.toStdString());
    QVERIFY2(planned.ok(), planned.error().c_str());
    QCOMPARE(planned->path.waypoints.size(), summary.at("waypoints").size());
    const CliRun validate = runCli({"validate", out});
    QCOMPARE(validate.code, 0);
  }

  void sameSeedSameWaypointsAcrossProcesses() {
    // The paper scene's last waypoint: the direct segment is blocked, so the search runs.
    const QStringList arguments{"plan", scenePath("paper.json"), "--goal-posture", "1.1", "-0.9", "0.7",
                                "--seed", "11"};
    const CliRun first = runCli(arguments);
    const CliRun second = runCli(arguments);
    QVERIFY2(first.code == 0, first.err.constData());
    QVERIFY2(second.code == 0, second.err.constData());
    const auto a = nlohmann::json::parse(first.out.toStdString());
    const auto b = nlohmann::json::parse(second.out.toStdString());
    QVERIFY(a.at("search_states").get<int>() > 2);
    QCOMPARE(a.at("waypoints").dump(), b.at("waypoints").dump());
  }

  void refusalsAreOneLine() {
    // The tip target inside the paper scene's wall (box 2).
    const CliRun inside = runCli({"plan", scenePath("paper.json"), "--goal-tip", "0.53", "-0.19"});
    QCOMPARE(inside.code, 1);
    QVERIFY(inside.err.contains("inside obstacle 2"));
    QCOMPARE(inside.err.count('\n'), 1);
    const CliRun bothGoals = runCli({"plan", scenePath("paper.json"), "--goal-tip", "0.5", "0.1",
                                     "--goal-posture", "0", "0", "0"});
    QCOMPARE(bothGoals.code, 2);
    QCOMPARE(bothGoals.err.count('\n'), 1);
    const CliRun badPlanner = runCli({"plan", scenePath("paper.json"), "--goal-tip", "0.5", "0.1",
                                      "--planner", "astar"});
    QCOMPARE(badPlanner.code, 2);
    QVERIFY(badPlanner.err.contains("rrt-connect"));
  }
};

QTEST_APPLESS_MAIN(TestCliPlan)
#include "test_cli_plan.moc"
