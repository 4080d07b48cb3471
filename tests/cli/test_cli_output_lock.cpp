// SPDX-License-Identifier: GPL-3.0-or-later
// Several real posturelab-cli processes writing one output folder never leave a torn set
// (engine/core/output_lock.hpp): a second `run --out D` while the first holds D is refused
// with exit 1 and a message naming the first process, and the first run's set stays whole;
// runs started together in one folder leave a summary whose every trace exists and belongs to
// it; a sweep and a run share a folder without refusing each other; shards of one sweep write
// one folder at once.
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>
#include <memory>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/types.h>
#include <unistd.h>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

QJsonObject readJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

/// A copy of the paper scene whose run lasts `duration` s (more steps: a run that takes a while).
QString longScene(const QString& folder, double duration) {
  QFile paper(paperScene());
  if (!paper.open(QIODevice::ReadOnly)) qFatal("no paper scene");
  QJsonObject scene = QJsonDocument::fromJson(paper.readAll()).object();
  QJsonObject timing = scene.value("timing").toObject();
  timing["duration"] = duration;
  scene["timing"] = timing;
  const QString path = folder + "/long.json";
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)) qFatal("cannot write the long scene");
  out.write(QJsonDocument(scene).toJson());
  return path;
}

/// Whether some process holds the lock file at `path` (tried without waiting, released at once).
bool lockHeld(const QString& path) {
  const int descriptor = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) return false;
  const bool held = ::flock(descriptor, LOCK_EX | LOCK_NB) != 0;
  ::close(descriptor);
  return held;
}

/// What is wrong with the run set in `folder` (empty when it is whole): summary.json lists
/// runs, a trace-<controller>.csv exists for each with steps / every + 1 rows (header aside),
/// and no trace of another controller is there.
QString tornSetProblem(const QString& folder, int every = 1) {
  const QJsonObject summary = readJson(folder + "/summary.json");
  const QJsonArray runs = summary.value("runs").toArray();
  if (runs.isEmpty()) return QStringLiteral("no summary.json with runs");
  QStringList named;
  for (const QJsonValue& value : runs) {
    const QJsonObject run = value.toObject();
    const QString trace = "trace-" + run.value("controller").toString() + ".csv";
    named << trace;
    QFile file(folder + "/" + trace);
    if (!file.open(QIODevice::ReadOnly)) return "summary.json names " + trace + ", which is missing";
    const qsizetype rows = file.readAll().count('\n') - 1;
    if (rows != run.value("steps").toInteger() / every + 1)
      return trace + QStringLiteral(" has %1 rows, its summary says %2 steps").arg(rows).arg(run.value("steps").toInteger());
  }
  for (const QString& name : QDir(folder).entryList({"trace-*.csv"}, QDir::Files))
    if (!named.contains(name)) return name + " is not in summary.json (another run's)";
  return {};
}

}  // namespace

class TestCliOutputLock : public QObject {
  Q_OBJECT

 private slots:
  void aSecondRunIntoAFolderBeingWrittenIsRefusedNamingTheFirst() {
    QTemporaryDir scratch;
    const QString out = scratch.filePath("out");
    const QString lockFile = out + "/.posturelab-run.lock";
    // The first run is stopped (SIGSTOP) once its record is in the lock file and the lock is
    // seen held: from there it holds the folder for sure. A run that ended before it could be
    // stopped is tried again, ten times longer.
    QProcess first;
    pid_t pid = 0;
    for (double duration = 40.0; pid == 0; duration *= 10.0) {
      QVERIFY2(duration < 1e6, "the first run always ended before it could be stopped");
      const QString scene = longScene(scratch.path(), duration);
      first.start(QStringLiteral(POSTURELAB_CLI_PATH),
                  {"run", scene, "--controller", "all", "--quiet", "--every", "100", "--out", out});
      QVERIFY(first.waitForStarted());
      const auto started = static_cast<pid_t>(first.processId());
      const QByteArray record = QByteArray("pid ") + QByteArray::number(started) + "\n";
      while (first.state() == QProcess::Running) {
        QFile file(lockFile);
        if (file.open(QIODevice::ReadOnly) && file.readAll().contains(record)) break;
        QTest::qWait(5);
      }
      if (::kill(started, SIGSTOP) == 0 && lockHeld(lockFile)) {
        pid = started;
      } else {
        ::kill(started, SIGCONT);
        if (first.state() != QProcess::NotRunning) QVERIFY(first.waitForFinished(posturelab::testing::kProcessWait));
      }
    }
    const Outcome second = runCli({"run", paperScene(), "--controller", "pd", "--quiet", "--out", out});
    QCOMPARE(::kill(pid, SIGCONT), 0);
    QCOMPARE(second.code, 1);
    QVERIFY2(second.err.contains(out + " is being written by process " + QString::number(pid) +
                                 " (posturelab-cli run, started "),
             qPrintable(second.err));
    QVERIFY(first.waitForFinished(posturelab::testing::kProcessWait));
    QCOMPARE(first.exitCode(), 0);
    const QString problem = tornSetProblem(out, 100);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QCOMPARE(readJson(out + "/summary.json").value("runs").toArray().size(), 4);
    // Free again once the first has ended.
    QCOMPARE(runCli({"run", paperScene(), "--controller", "pd", "--quiet", "--out", out}).code, 0);
    QVERIFY2(tornSetProblem(out).isEmpty(), qPrintable(tornSetProblem(out)));
  }

  void runsStartedTogetherLeaveOneWholeSet() {
    // Four runs of different controllers into one folder at once, several rounds: whichever
    // wins, the set left is one run's.
    QTemporaryDir scratch;
    const QString out = scratch.filePath("out");
    const QStringList controllers{"pd", "feedforward", "open-loop", "computed-torque"};
    for (int round = 0; round < 4; ++round) {
      std::vector<std::unique_ptr<QProcess>> runs;
      for (const QString& controller : controllers) {
        runs.push_back(std::make_unique<QProcess>());
        runs.back()->start(QStringLiteral(POSTURELAB_CLI_PATH),
                           {"run", paperScene(), "--controller", controller, "--quiet", "--out", out});
      }
      int succeeded = 0;
      for (auto& process : runs) {
        const Outcome outcome = posturelab::testing::finishProcess<QString>(*process);
        QVERIFY2(outcome.code == 0 || (outcome.code == 1 && outcome.err.contains("is being written by")),
                 qPrintable(outcome.err));
        succeeded += outcome.code == 0;
      }
      QVERIFY(succeeded >= 1);
      const QString problem = tornSetProblem(out);
      QVERIFY2(problem.isEmpty(), qPrintable(QStringLiteral("round %1: ").arg(round) + problem));
    }
  }

  void aSweepAndARunShareAFolder() {
    QTemporaryDir scratch;
    const QString out = scratch.filePath("out");
    QProcess sweep;
    sweep.start(QStringLiteral(POSTURELAB_CLI_PATH),
                {"sweep", paperScene(), "--vary", "/controller/kp=1,2,3,4", "--jobs", "1", "--out", out});
    const Outcome run = runCli({"run", paperScene(), "--quiet", "--out", out});
    const Outcome swept = posturelab::testing::finishProcess<QString>(sweep);
    QCOMPARE(run.code, 0);
    QVERIFY2(swept.code == 0, qPrintable(swept.err));
    QVERIFY(QFile::exists(out + "/sweep.csv"));
    QVERIFY2(tornSetProblem(out).isEmpty(), qPrintable(tornSetProblem(out)));
  }

  void twoShardsOfOneSweepWriteOneFolderAtOnce() {
    // Shards have their own locks: they never refuse each other.
    QTemporaryDir scratch;
    const QString out = scratch.filePath("out");
    QProcess first, second;
    const QStringList arguments{"sweep", paperScene(), "--vary", "/controller/kp=1,2,3,4,5,6", "--jobs", "1",
                                "--shard", "1/2", "--out", out};
    first.start(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
    second.start(QStringLiteral(POSTURELAB_CLI_PATH), QStringList(arguments).replaceInStrings("1/2", "2/2"));
    QCOMPARE(posturelab::testing::finishProcess<QString>(first).code, 0);
    QCOMPARE(posturelab::testing::finishProcess<QString>(second).code, 0);
    QCOMPARE(runCli({"sweep-merge", out}).code, 0);
    QVERIFY(QFile::exists(out + "/sweep.csv"));
  }
};

QTEST_GUILESS_MAIN(TestCliOutputLock)
#include "test_cli_output_lock.moc"
