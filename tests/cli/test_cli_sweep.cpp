// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli sweep and sweep-merge, the real binary: the table's columns and grid order,
// validation by pointer before anything runs, a diverged run as a row, --traces, progress on
// stderr, and four shards through GNU parallel merged into the unsharded table (every column
// but sim_seconds equal), with missing and foreign shards refused by name.
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "support/cli_process.hpp"

namespace {

/// A hang guard, not a timing limit [ms].
constexpr int kWait = 600000;

using Outcome = posturelab::testing::ProcessOutcome<QString>;

Outcome run(const QString& program, const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(program, arguments, kWait);
}

Outcome runCli(const QStringList& arguments) { return run(QStringLiteral(POSTURELAB_CLI_PATH), arguments); }

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

QList<QStringList> readCsv(const QString& path) {
  QFile file(path);
  QList<QStringList> rows;
  if (!file.open(QIODevice::ReadOnly)) return rows;
  for (const QByteArray& line : file.readAll().split('\n'))
    if (!line.isEmpty()) rows << QString::fromUtf8(line).split(',');
  return rows;
}

/// The rows with the sim_seconds column (wall time) dropped.
QList<QStringList> withoutSimSeconds(QList<QStringList> rows) {
  const qsizetype column = rows.isEmpty() ? -1 : rows.front().indexOf("sim_seconds");
  for (QStringList& row : rows)
    if (column >= 0) row.removeAt(column);
  return rows;
}

const QStringList kGrid = {"--vary", "/controller/kp=1:8:4", "--vary", "/simulation/integrator=euler,rk4",
                           "--controller", "all"};

}  // namespace

class TestCliSweep : public QObject {
  Q_OBJECT

 private slots:
  void tableHasTheColumnsInGridOrder() {
    QTemporaryDir dir;
    const Outcome result = runCli(QStringList{"sweep", paperScene()} + kGrid + QStringList{"--jobs", "2", "--out", dir.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    const auto rows = readCsv(dir.filePath("sweep.csv"));
    QCOMPARE(rows.size(), 1 + 4 * 2 * 4);
    QCOMPARE(rows.front(), (QStringList{"run", "/controller/kp", "/simulation/integrator", "controller", "plant", "status",
                                        "steps", "max_posture_error", "rms_posture_error", "max_tip_error",
                                        "rms_tip_error", "max_abs_torque", "spectral_radius", "sim_seconds"}));
    for (int r = 0; r < 32; ++r) {
      const QStringList& row = rows[r + 1];
      QCOMPARE(row[0], QString::number(r));
      QCOMPARE(row[1], QStringList({"1", "3.333333333333333", "5.666666666666666", "8"})[r / 8]);
      QCOMPARE(row[2], QString(r / 4 % 2 == 0 ? "euler" : "rk4"));
      QCOMPARE(row[3], QStringList({"open-loop", "pd", "feedforward", "computed-torque"})[r % 4]);
      QCOMPARE(row[4], QString("rigid"));
    }
    // Every run is a row with its status (the paper's PD run touches the overhead disc).
    int collisions = 0;
    for (int r = 1; r <= 32; ++r) {
      QVERIFY2(QStringList({"ok", "diverged", "collision"}).contains(rows[r][5]), qPrintable(rows[r].join(',')));
      collisions += rows[r][5] == "collision";
    }
    QVERIFY(collisions > 0);
    QVERIFY2(result.err.contains("sweep: 32/32 runs"), qPrintable(result.err));
    // A row is the run of its scene: the paper run (kp = 4 is not on this grid; kp = 1, euler, feedforward is row 2).
    QTemporaryDir single;
    QFile original(paperScene());
    QVERIFY(original.open(QIODevice::ReadOnly));
    QJsonObject scene = QJsonDocument::fromJson(original.readAll()).object();
    QJsonObject controller = scene["controller"].toObject();
    controller["kp"] = 1;
    scene["controller"] = controller;
    QFile variant(single.filePath("kp1.json"));
    QVERIFY(variant.open(QIODevice::WriteOnly));
    variant.write(QJsonDocument(scene).toJson());
    variant.close();
    const Outcome one = runCli({"run", variant.fileName(), "--controller", "feedforward", "--out", single.path()});
    QVERIFY2(one.code == 0, qPrintable(one.err));
    QFile summary(single.filePath("summary.json"));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    const QJsonObject runJson = QJsonDocument::fromJson(summary.readAll()).object()["runs"].toArray()[0].toObject();
    QCOMPARE(rows[3][7].toDouble(), runJson["max_posture_error"].toDouble());
    QCOMPARE(rows[3][11].toDouble(), runJson["max_abs_torque"].toDouble());
  }

  void badPointersAndValuesAreRefusedBeforeAnyRun() {
    QTemporaryDir dir;
    const QString out = dir.filePath("out");
    Outcome result = runCli({"sweep", paperScene(), "--vary", "/controller/gain=1,2", "--out", out});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("/controller/gain: not a key of the scene"), qPrintable(result.err));
    result = runCli({"sweep", paperScene(), "--vary", "/arm/link_mass=0.3,-1", "--out", out});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("/arm/link_mass = -1): /arm/link_mass"), qPrintable(result.err));
    QCOMPARE(result.err.count('\n'), 1);
    result = runCli({"sweep", paperScene(), "--vary", "/controller/kp=1:2", "--out", out});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("expected a:b:n or a:b:n:log"), qPrintable(result.err));
    result = runCli({"sweep", paperScene(), "--vary", "/controller/kp=1,2", "--shard", "5/4", "--out", out});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("--shard"), qPrintable(result.err));
    QVERIFY(!QFile::exists(out + "/sweep.csv"));
  }

  void tracesAreWrittenPerRun() {
    QTemporaryDir dir;
    const Outcome result = runCli({"sweep", paperScene(), "--vary", "/controller/kv=0.02,0.04", "--traces",
                                   "--out", dir.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    const auto table = readCsv(dir.filePath("sweep.csv"));
    QCOMPARE(table.size(), 3);
    // kv = 0.04 is past explicit Euler's edge at 5 ms: that run diverges, and its trace stops there.
    QCOMPARE(table[2][4], QString("diverged"));
    for (int r = 0; r < 2; ++r) {
      const auto trace = readCsv(dir.filePath(QString("trace-%1.csv").arg(r)));
      // header, then steps + 1 rows when the run ended, steps rows when it diverged (the bad state is not written)
      QCOMPARE(trace.size(), table[r + 1][5].toInt() + (table[r + 1][4] == "diverged" ? 1 : 2));
      QCOMPARE(trace.front().front(), QString("t"));
    }
    QCOMPARE(readCsv(dir.filePath("trace-0.csv")).size(), 1602);
  }

  void shardsThroughGnuParallelMergeIntoTheWholeSweep() {
    const QString parallel = QStandardPaths::findExecutable("parallel");
    if (parallel.isEmpty()) QFAIL("GNU parallel is not installed (packaging/install-deps.sh installs it)");
    QTemporaryDir whole, sharded;
    Outcome result = runCli(QStringList{"sweep", paperScene()} + kGrid + QStringList{"--jobs", "1", "--out", whole.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    // parallel posturelab-cli sweep … --shard {}/4 ::: 1 2 3 4
    QStringList arguments = {"--will-cite", "--halt", "now,fail=1", "-j", "2", POSTURELAB_CLI_PATH, "sweep", paperScene()};
    arguments << kGrid << QStringList{"--jobs", "1", "--shard", "{}/4", "--out", sharded.path(), ":::", "1", "2", "3", "4"};
    result = run(parallel, arguments);
    QVERIFY2(result.code == 0, qPrintable(result.err));
    for (int k = 1; k <= 4; ++k) QVERIFY(QFile::exists(sharded.filePath(QString("sweep-%1-of-4.csv").arg(k))));
    QCOMPARE(readCsv(sharded.filePath("sweep-2-of-4.csv")).size(), 1 + 8);
    result = runCli({"sweep-merge", sharded.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    const auto merged = readCsv(sharded.filePath("sweep.csv"));
    const auto expected = readCsv(whole.filePath("sweep.csv"));
    QCOMPARE(merged.size(), 33);
    QCOMPARE(withoutSimSeconds(merged), withoutSimSeconds(expected));

    // A missing shard and a shard of another grid are refused by name.
    QFile::rename(sharded.filePath("sweep-3-of-4.csv"), sharded.filePath("elsewhere.csv"));
    result = runCli({"sweep-merge", sharded.path()});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("sweep-3-of-4.csv: missing"), qPrintable(result.err));
    result = runCli({"sweep", paperScene(), "--vary", "/controller/kp=1:9:4", "--vary", "/simulation/integrator=euler,rk4",
                     "--controller", "all", "--shard", "3/4", "--out", sharded.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    result = runCli({"sweep-merge", sharded.path()});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("sweep-3-of-4.csv: a different sweep than sweep-1-of-4.csv"), qPrintable(result.err));
  }
};

QTEST_APPLESS_MAIN(TestCliSweep)
#include "test_cli_sweep.moc"
