// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli run, the real binary: files, CSV header, rows, summary.json keys, exit codes.
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QMap>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

/// Runs posturelab-cli with `arguments` in `workingDirectory` (empty: this process's).
Outcome runCli(const QStringList& arguments, const QString& workingDirectory = {}) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments,
                                                  posturelab::testing::kProcessWait, workingDirectory);
}

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

/// Writes the paper scene, changed by `edit`, to `dir`/`name` and returns its path (empty on failure).
template <class Edit>
QString writePaperVariant(const QTemporaryDir& dir, const QString& name, Edit edit) {
  QFile original(paperScene());
  if (!original.open(QIODevice::ReadOnly)) return {};
  QJsonObject scene = QJsonDocument::fromJson(original.readAll()).object();
  edit(scene);
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(QJsonDocument(scene).toJson());
  return path;
}

/// The first run of DIR/summary.json.
QJsonObject firstSummaryRun(const QString& path) {
  QFile summary(path);
  if (!summary.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(summary.readAll()).object()["runs"].toArray()[0].toObject();
}

QString expectedHeader(int n) {
  QStringList names = {"t", "z", "zdot", "zddot", "a1_des", "a2_des", "alpha0_des", "a1", "a2",
                       "alpha0", "posture_error", "tip_x_des", "tip_y_des", "tip_x", "tip_y", "tip_error"};
  for (const char* group : {"q_des_", "qdot_des_", "qddot_des_", "q_", "qdot_", "tau_ff_", "tau_"})
    for (int i = 1; i <= n; ++i) names << QString("%1%2").arg(group).arg(i);
  names << "collision" << "contact_force" << "contact_links";
  return names.join(',');
}

}  // namespace

class TestCliRun : public QObject {
  Q_OBJECT

 private slots:
  void writesTracesAndSummary() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath("out");
    const Outcome result = runCli({"run", paperScene(), "--controller", "all", "--out", out});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    // PD lags the path by ≈ 0.14 rad and its arm clips the overhead disc: one line on stderr
    // says so (a collision is a result; the run still completes). The other lines there are
    // the stability estimate's notes (open loop grows along the path).
    const QStringList reasons = result.err.split('\n', Qt::SkipEmptyParts).filter(QRegularExpression("^(?!.*: note \\()"));
    QCOMPARE(reasons.size(), 1);
    QVERIFY2(!result.out.contains("note"), qPrintable(result.out));
    QVERIFY2(result.err.contains("pd: collision") && result.err.contains("overhead disc"), qPrintable(result.err));
    for (const char* name : {"open-loop", "pd", "feedforward", "computed-torque"}) {
      QVERIFY(result.out.contains(name));
      QFile csv(out + "/trace-" + name + ".csv");
      QVERIFY2(csv.open(QIODevice::ReadOnly), name);
      const QList<QByteArray> lines = csv.readAll().split('\n');
      QCOMPARE(QString::fromUtf8(lines.front()), expectedHeader(10));
      QCOMPARE(lines.size(), 1 + 1601 + 1);  // header, rows k = 0 … 1600, empty after the last '\n'
      QVERIFY(lines.back().isEmpty());
      QCOMPARE(lines[1].split(',').size(), 16 + 7 * 10 + 3);
      QCOMPARE(lines[1601].split(',').front(), QByteArray("8"));
    }
    QFile summaryFile(out + "/summary.json");
    QVERIFY(summaryFile.open(QIODevice::ReadOnly));
    QJsonParseError error;
    const QJsonDocument summary = QJsonDocument::fromJson(summaryFile.readAll(), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    QVERIFY(summary.object().contains("scene"));
    const QJsonArray runs = summary.object().value("runs").toArray();
    QCOMPARE(runs.size(), 4);
    for (const auto& value : runs) {
      const QJsonObject entry = value.toObject();
      for (const char* key : {"controller", "plant", "status", "steps", "max_posture_error",
                              "rms_posture_error", "max_tip_error", "rms_tip_error",
                              "max_abs_torque", "sim_seconds", "spectral_radius"})
        QVERIFY2(entry.contains(key), key);
      const bool pd = entry.value("controller").toString() == QStringLiteral("pd");
      QCOMPARE(entry.value("status").toString(), pd ? QStringLiteral("collision") : QStringLiteral("ok"));
      QCOMPARE(entry.value("plant").toString(), QStringLiteral("rigid"));
      QCOMPARE(entry.value("steps").toInt(), 1600);
    }
    // No temporaries are left behind; the folder's lock file stays (engine/core/output_lock.hpp).
    QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden).size(), 6);
    QVERIFY(QFile::exists(out + "/.posturelab-run.lock"));
  }

  void withoutOutWritesNothing() {
    // run in an empty folder: without --out nothing appears there (nor beside the scene)
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QStringList scenesBefore = QDir(POSTURELAB_SCENES_DIR).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
    const Outcome result = runCli({"run", paperScene(), "--controller", "pd"}, dir.path());
    QCOMPARE(result.code, 0);
    QVERIFY(result.out.contains("pd"));
    QVERIFY(!result.out.contains("feedforward"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), QStringList());
    QCOMPARE(QDir(POSTURELAB_SCENES_DIR).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), scenesBefore);
  }

  void oneRunWithoutOutPrintsWhatAKeptTracePrints() {
    // Without --out one controller's run keeps no trace rows (its summary is gathered as they
    // stream by); with several the traces are kept. The same controller's summary must be the
    // same bits either way, sim_seconds aside: PD collides (contact columns), open loop grows.
    const Outcome all = runCli({"run", paperScene(), "--controller", "all", "--json"});
    QVERIFY2(all.code == 0, qPrintable(all.err));
    for (const char* controller : {"pd", "open-loop", "feedforward"}) {
      const Outcome alone = runCli({"run", paperScene(), "--controller", controller, "--json"});
      QVERIFY2(alone.code == 0, qPrintable(alone.err));
      QJsonObject single = QJsonDocument::fromJson(alone.out.toUtf8()).object()["runs"].toArray()[0].toObject();
      QJsonObject kept;
      for (const auto& value : QJsonDocument::fromJson(all.out.toUtf8()).object()["runs"].toArray())
        if (value.toObject()["controller"].toString() == QLatin1String(controller)) kept = value.toObject();
      QVERIFY2(single.contains("path_spectral_radius") && single.contains("max_contact_force"), controller);
      single.remove("sim_seconds");
      kept.remove("sim_seconds");
      QCOMPARE(QJsonDocument(single).toJson(), QJsonDocument(kept).toJson());
    }
  }

  void badInputIsOneLineAndExitTwo_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::newRow("no scene") << QStringList{"run"};
    QTest::newRow("missing file") << QStringList{"run", "/nonexistent/scene.json"};
    QTest::newRow("unknown controller") << QStringList{"run", paperScene(), "--controller", "magic"};
    QTest::newRow("unknown plant") << QStringList{"run", paperScene(), "--plant", "water"};
    QTest::newRow("unknown option") << QStringList{"run", paperScene(), "--speed", "2"};
  }

  void badInputIsOneLineAndExitTwo() {
    QFETCH(QStringList, arguments);
    const Outcome result = runCli(arguments);
    QCOMPARE(result.code, 2);
    QVERIFY(result.out.isEmpty());
    QCOMPARE(result.err.count('\n'), 1);
    QVERIFY(result.err.endsWith('\n'));
  }

  void box2dPlantRuns() {
    // The Box2D plant steps semi-implicitly; its controller runs at 1 ms between the 5 ms
    // trace rows (control_substeps 5), and the paper's result holds there too.
    QTemporaryDir dir;
    const Outcome result = runCli({"run", paperScene(), "--controller", "all", "--plant", "box2d",
                                   "--out", dir.path()});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    QFile summary(dir.filePath("summary.json"));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    const QJsonArray runs = QJsonDocument::fromJson(summary.readAll()).object()["runs"].toArray();
    QCOMPARE(runs.size(), 4);
    QMap<QString, double> maxError;
    for (const auto& value : runs) {
      const QJsonObject entry = value.toObject();
      QCOMPARE(entry.value("plant").toString(), QStringLiteral("box2d"));
      QCOMPARE(entry.value("integrator").toString(), QStringLiteral("semi-implicit-euler"));
      QCOMPARE(entry.value("control_substeps").toInt(), 5);
      QCOMPARE(entry.value("steps").toInt(), 1600);
      maxError[entry.value("controller").toString()] = entry.value("max_posture_error").toDouble();
    }
    QVERIFY(maxError["feedforward"] < 0.2 * maxError["pd"]);
    QVERIFY(maxError["pd"] < maxError["open-loop"]);
  }

  void divergedRunExitsOne() {
    QTemporaryDir dir;
    const QString path = writePaperVariant(dir, "unstable.json", [](QJsonObject& scene) {
      QJsonObject simulation = scene.value("simulation").toObject();
      simulation["integrator"] = "semi-implicit-euler";
      scene["simulation"] = simulation;
    });
    QVERIFY(!path.isEmpty());
    const Outcome result = runCli({"run", path, "--controller", "pd", "--out", dir.filePath("o")});
    QCOMPARE(result.code, 1);
    QVERIFY(result.out.contains("diverged"));
    // The reason, and the stability estimate's note (notes go to stderr, never stdout).
    QCOMPARE(result.err.count('\n'), 2);
    QVERIFY(result.err.contains("step"));
    QVERIFY2(result.err.contains("note (pd): unstable") && !result.out.contains("note"), qPrintable(result.err));
    const QJsonObject entry = firstSummaryRun(dir.filePath("o/summary.json"));
    QCOMPARE(entry.value("status").toString(), QStringLiteral("diverged"));
    QVERIFY(entry.value("spectral_radius").toDouble() > 1.0);
  }

  void collisionIsMarkedAndReported() {
    // A disc over the middle of the straight start posture (links along the x axis).
    QTemporaryDir dir;
    const QString path = writePaperVariant(dir, "blocked.json", [](QJsonObject& scene) {
      QJsonArray obstacles = scene.value("obstacles").toArray();
      obstacles.append(QJsonObject{{"type", "circle"}, {"name", "post"},
                                   {"center", QJsonArray{0.42, 0.0}}, {"radius", 0.02}});
      scene["obstacles"] = obstacles;
    });
    QVERIFY(!path.isEmpty());
    const Outcome result = runCli({"run", path, "--controller", "feedforward", "--out", dir.filePath("o")});
    QCOMPARE(result.code, 0);  // a collision is a result, not a failed run
    QVERIFY2(result.err.contains("link") && result.err.contains("post"), qPrintable(result.err));
    QCOMPARE(result.err.count('\n'), 1);
    QCOMPARE(firstSummaryRun(dir.filePath("o/summary.json")).value("status").toString(),
             QStringLiteral("collision"));
    QFile trace(dir.filePath("o/trace-feedforward.csv"));
    QVERIFY(trace.open(QIODevice::ReadOnly));
    trace.readLine();
    const QByteArray firstRow = trace.readLine().trimmed();
    // collision 1, no force (the rigid arm overlaps), links 5 and 6 over the post
    QVERIFY2(firstRow.endsWith(",1,0,2"), firstRow.constData());
  }
};

QTEST_APPLESS_MAIN(TestCliRun)
#include "test_cli_run.moc"
