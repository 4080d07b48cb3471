// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli against hostile input (issue 14), the real binary: every refusal is one line
// and exit 2, out-of-budget runs are refused up front, nothing non-finite is printed, a full
// stdout is an error, interrupted runs leave no temporaries and exit 128 + signal, a write
// beyond `ulimit -f` is reported, and an output folder reflects one run.
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>

#include <sys/resource.h>
#include <unistd.h>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

Outcome finish(QProcess& process) { return posturelab::testing::finishProcess<QString>(process, 600000); }

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments, 600000);
}

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

QJsonObject paperObject() {
  QFile original(paperScene());
  if (!original.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(original.readAll()).object();
}

QString writeText(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(text);
  return path;
}

/// The paper scene, changed by `edit`, written to dir/name.
template <class Edit>
QString writePaperVariant(const QTemporaryDir& dir, const QString& name, Edit edit) {
  QJsonObject scene = paperObject();
  edit(scene);
  return writeText(dir, name, QJsonDocument(scene).toJson());
}

/// Staged temporaries in `folder` (".<name>.tmp-<n>"; the folder's lock file,
/// .posturelab-run.lock, is not one).
QStringList hiddenFiles(const QString& folder) {
  return QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).filter(QRegularExpression("^\\..*\\.tmp-"));
}

/// A one-line refusal with exit 2 that contains `needle`.
void expectRefusal(const Outcome& result, const QString& needle) {
  QVERIFY2(result.code == 2, qPrintable(QString("rc %1: %2").arg(result.code).arg(result.err)));
  QVERIFY2(result.err.count('\n') == 1, qPrintable(result.err.left(400)));
  QVERIFY2(result.err.contains(needle), qPrintable(result.err.left(400)));
  QVERIFY(result.out.isEmpty());
}

/// A long-ish run of the paper arm (16 001 rows at 0.5 ms): ≈ 25 MB of CSV per controller.
QString longScene(const QTemporaryDir& dir) {
  return writePaperVariant(dir, "long.json", [](QJsonObject& s) {
    QJsonObject simulation = s["simulation"].toObject();
    simulation["dt"] = 0.0005;
    s["simulation"] = simulation;
  });
}

}  // namespace

class TestCliHostile : public QObject {
  Q_OBJECT

 private slots:
  void deepNestingIsRefusedByValidateAndRun() {
    QTemporaryDir dir;
    const QString path = writeText(dir, "deep.json", QByteArray(100000, '[') + QByteArray(100000, ']'));
    for (const char* command : {"validate", "run"}) expectRefusal(runCli({command, path}), "nested deeper than 256 levels");
  }

  void duplicateKeysAndUtf16AreNamed() {
    QTemporaryDir dir;
    QByteArray text = QJsonDocument(paperObject()).toJson();
    text.replace("\"links\": 10", "\"links\": 10, \"links\": 11");
    expectRefusal(runCli({"validate", writeText(dir, "twice.json", text)}), "/arm/links: duplicate key");
    const QString scene = QString::fromUtf8(QJsonDocument(paperObject()).toJson());
    QByteArray utf16("\xFF\xFE", 2);
    utf16 += QByteArray(reinterpret_cast<const char*>(scene.utf16()), scene.size() * 2);
    expectRefusal(runCli({"validate", writeText(dir, "utf16.json", utf16)}), "the file is UTF-16; save it as UTF-8");
  }

  void runsOverTheMemoryBudgetAreRefusedUpFront() {
    QTemporaryDir dir;
    const QString longRun = writePaperVariant(dir, "steps.json", [](QJsonObject& s) {
      QJsonObject timing = s["timing"].toObject();
      timing["duration"] = 10000.0;  // 2 000 000 steps at 5 ms … at 1 ms: 10 000 000
      s["timing"] = timing;
      QJsonObject simulation = s["simulation"].toObject();
      simulation["dt"] = 0.001;
      s["simulation"] = simulation;
    });
    const QString manyLinks = writePaperVariant(dir, "links.json", [](QJsonObject& s) {
      QJsonObject arm = s["arm"].toObject();
      arm["links"] = 100000;
      arm["link_length"] = 0.00001;
      s["arm"] = arm;
      s["obstacles"] = QJsonArray();
    });
    for (const QString& scene : {longRun, manyLinks}) {
      for (const char* command : {"validate", "run"}) {
        const Outcome result = runCli({command, scene});
        expectRefusal(result, "the limit is 2 GiB: raise --memory-limit");
        QVERIFY2(result.err.contains("needs ≈ "), qPrintable(result.err));
      }
    }
    // validate with a larger budget passes; run with one that is too small says so.
    const Outcome raised = runCli({"validate", longRun, "--memory-limit", "16G"});
    QVERIFY2(raised.code == 0, qPrintable(raised.err));
    expectRefusal(runCli({"run", paperScene(), "--memory-limit", "1M"}), "the limit is 1 MiB");
    expectRefusal(runCli({"run", paperScene(), "--memory-limit", "lots"}), "--memory-limit");
    // all four controllers keep four traces: the estimate counts them
        // (one run: ≈ 35 MB with the fixed part, four: ≈ 38 MB)
    QCOMPARE(runCli({"run", paperScene(), "--memory-limit", "36M"}).code, 0);
    expectRefusal(runCli({"run", paperScene(), "--controller", "all", "--memory-limit", "36M"}),
                  "for the traces (4 × 1601 rows × 89 columns); the limit is 36 MiB");
  }

  void magnitudesAreRefusedAndNothingNonFiniteIsPrinted() {
    expectRefusal(runCli({"ik", "--links", "10", "--link-length", "0.08", "--x", "0.5", "--y", "0.3", "--alpha0", "1e300"}),
                  "--alpha0");
    expectRefusal(runCli({"fk", "--links", "10", "--link-length", "1e308", "--posture", "0", "0", "0"}), "--link-length");
    expectRefusal(runCli({"fk", "--links", "10", "--link-length", "0.08", "--posture", "1e155", "0", "0"}), "--posture");
    expectRefusal(runCli({"ik", "--links", "10", "--link-length", "0.08", "--x", "1e300", "--y", "0", "--alpha0", "0"}),
                  "--x");
    // At the bounds the answer is finite JSON (no null anywhere).
    const Outcome fk = runCli({"fk", "--links", "100000", "--link-length", "0.1", "--posture", "1000", "-1000", "1000"});
    QVERIFY2(fk.code == 0, qPrintable(fk.err));
    QVERIFY(!fk.out.contains("null"));
  }

  void planWritesOnlyScenesThatValidate() {
    QTemporaryDir dir;
    const QString out = dir.filePath("planned.json");
    // goal = start (the paper scene's first waypoint is 0 0 0)
    expectRefusal(runCli({"plan", paperScene(), "--goal-posture", "0", "0", "0", "--out", out}), "start posture");
    expectRefusal(runCli({"plan", paperScene(), "--goal-posture", "1e300", "0", "0", "--out", out}), "--goal-posture");
    QVERIFY(!QFile::exists(out));
    // an --out that cannot be written is the user's to fix: 2
    expectRefusal(runCli({"plan", paperScene(), "--goal-tip", "0.45", "0.35", "--out", dir.filePath("no/such/dir/x.json")}),
                  "no/such/dir/x.json");
    const Outcome planned = runCli({"plan", paperScene(), "--goal-tip", "0.45", "0.35", "--out", out});
    QVERIFY2(planned.code == 0, qPrintable(planned.err));
    const Outcome valid = runCli({"validate", out});
    QVERIFY2(valid.code == 0, qPrintable(valid.err));
  }

  void fullStdoutIsAnError() {
    for (const QStringList& arguments :
         {QStringList{"fk", "--links", "10", "--link-length", "0.08", "--posture", "0.1", "0.2", "0.3"},
          QStringList{"validate", paperScene()}, QStringList{"run", paperScene()}}) {
      QProcess process;
      process.setStandardOutputFile("/dev/full");
      process.start(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
      const Outcome result = finish(process);
      QVERIFY2(result.code == 1, qPrintable(arguments.join(' ') + ": rc " + QString::number(result.code)));
      QVERIFY2(result.err.contains("cannot write to standard output (No space left on device)"), qPrintable(result.err));
    }
  }

  void interruptedRunsRemoveTheirTemporaries_data() {
    QTest::addColumn<int>("signal");
    QTest::newRow("SIGTERM") << int(SIGTERM);
    QTest::newRow("SIGINT") << int(SIGINT);
  }
  void interruptedRunsRemoveTheirTemporaries() {
    QFETCH(int, signal);
    QTemporaryDir dir;
    const QString out = dir.filePath("out");
    QProcess process;
    process.start(QStringLiteral(POSTURELAB_CLI_PATH),
                  {"run", longScene(dir), "--controller", "all", "--plots", "png", "--out", out});
    QVERIFY(process.waitForStarted());
    // Wait (by event, not by time) until the first temporary is on disk, then interrupt.
    bool staging = false;
    while (!staging && process.state() == QProcess::Running) {
      staging = !hiddenFiles(out).isEmpty();
      if (!staging) QTest::qWait(2);
    }
    // A run of four controllers at 0.5 ms streams its traces (114 MB) into temporaries for
    // most of its time (seen in 29 of 35 polls over a run of about a second, release build):
    // a run that ends with none ever seen no longer stages its writes.
    QVERIFY2(staging, "the run ended without a temporary beside its outputs: writes are no longer staged");
    ::kill(static_cast<pid_t>(process.processId()), signal);
    const Outcome result = finish(process);
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(result.code, 128 + signal);
    QVERIFY2(result.err.contains("nothing was left half-written"), qPrintable(result.err));
    QCOMPARE(hiddenFiles(out), QStringList());
  }

  void writeBeyondTheFileSizeLimitIsReported() {
    // ulimit -f 1000 KiB: the traces do not fit. SIGXFSZ is ignored, the write error reported.
    QTemporaryDir dir;
    const QString out = dir.filePath("out");
    QProcess process;
    process.setChildProcessModifier([] {
      const rlimit limit{1024000, 1024000};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    });
    process.start(QStringLiteral(POSTURELAB_CLI_PATH), {"run", longScene(dir), "--out", out});
    const Outcome result = finish(process);
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    // like every --out that cannot be written: 2
    QVERIFY2(result.code == 2, qPrintable(QString("rc %1: %2").arg(result.code).arg(result.err)));
    QVERIFY2(result.err.contains("File too large"), qPrintable(result.err));
    QCOMPARE(hiddenFiles(out), QStringList());
    QVERIFY(!QFile::exists(out + "/summary.json"));
  }

  void outputFolderReflectsOneRun() {
    QTemporaryDir dir;
    const QString out = dir.filePath("out");
    const Outcome all = runCli({"run", paperScene(), "--controller", "all", "--plots", "png", "--out", out});
    QVERIFY2(all.code == 0, qPrintable(all.err));
    QVERIFY(QFile::exists(out + "/trace-open-loop.csv") && QFile::exists(out + "/errors.png"));
    // A temporary that a killed run left, and a file of the user's that is not ours.
    writeText(dir, "out/.trace-pd.csv.tmp-1234", "partial");
    writeText(dir, "out/notes.txt", "mine");
    const Outcome one = runCli({"run", paperScene(), "--controller", "feedforward", "--out", out});
    QVERIFY2(one.code == 0, qPrintable(one.err));
    QStringList left = QDir(out).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
    left.sort();
    QCOMPARE(left, (QStringList{".posturelab-run.lock", "notes.txt", "summary.json", "trace-feedforward.csv"}));
    QVERIFY2(one.err.contains("removed files of an earlier run: .trace-pd.csv.tmp-1234, errors.png"), qPrintable(one.err));
  }
};

QTEST_GUILESS_MAIN(TestCliHostile)
#include "test_cli_hostile.moc"
