// SPDX-License-Identifier: GPL-3.0-or-later
// Every file the command-line program writes survives a power loss once the command has said
// it is done: watched from outside by strace(1) (the kernel's own record of the system calls,
// nothing of ours), each output file's temporary is fsynced before it is renamed over the
// file, and the file's folder is fsynced after the rename — for run, sweep, stability and
// export. (engine/core/atomic_file.hpp; strace comes from packaging/install-deps.sh.)
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

/// One traced system call, in the order the kernel saw it.
struct Call {
  enum Kind { Fsync, Rename } kind;
  QString path, target;  ///< fsync: the file's path; rename: from path to target
};

/// Runs posturelab-cli under `strace -f -y` and returns the fsync and rename calls that
/// succeeded. Ends the test when strace is missing or the command fails.
QList<Call> tracedCalls(const QStringList& arguments, const QString& scratch) {
  const QString strace = QStandardPaths::findExecutable(QStringLiteral("strace"));
  if (strace.isEmpty()) qFatal("strace is not installed (packaging/install-deps.sh installs it)");
  const QString log = scratch + QStringLiteral("/strace.log");
  QStringList command{QStringLiteral("-f"), QStringLiteral("-qq"), QStringLiteral("-y"), QStringLiteral("-o"), log,
                      QStringLiteral("-e"), QStringLiteral("trace=fsync,fdatasync,rename,renameat,renameat2"),
                      QStringLiteral(POSTURELAB_CLI_PATH)};
  command << arguments;
  const Outcome outcome = posturelab::testing::runProcess<QString>(strace, command);
  if (outcome.code != 0) qFatal("posturelab-cli %s failed: %s", qPrintable(arguments.join(' ')), qPrintable(outcome.err));
  QFile file(log);
  if (!file.open(QIODevice::ReadOnly)) qFatal("no strace log");
  // fsync(3</d/.f.tmp-1>) = 0 · rename("/d/.f.tmp-1", "/d/f") = 0 ·
  // renameat2(AT_FDCWD, "/d/.f.tmp-1", AT_FDCWD, "/d/f", RENAME_NOREPLACE) = 0
  static const QRegularExpression fsync(QStringLiteral(R"re((?:fsync|fdatasync)\(\d+<([^>]*)>\)\s+= 0)re"));
  static const QRegularExpression rename(
      QStringLiteral(R"re(rename(?:at2?)?\((?:[^,]+, )?"([^"]*)", (?:[^,]+, )?"([^"]*)".*\)\s+= 0)re"));
  QList<Call> calls;
  for (const QByteArray& raw : file.readAll().split('\n')) {
    const QString line = QString::fromUtf8(raw);
    if (const auto m = fsync.match(line); m.hasMatch())
      calls.push_back({Call::Fsync, m.captured(1), {}});
    else if (const auto r = rename.match(line); r.hasMatch())
      calls.push_back({Call::Rename, QFileInfo(r.captured(1)).absoluteFilePath(), QFileInfo(r.captured(2)).absoluteFilePath()});
  }
  return calls;
}

/// What is not durable about the visible files in `folder` (empty when all are): each must
/// have been renamed into place from a temporary fsynced before the rename, and the folder
/// fsynced after it; there must be `expectedFiles` of them.
QString durabilityProblem(const QList<Call>& calls, const QString& folder, int expectedFiles) {
  const QStringList files = QDir(folder).entryList(QDir::Files);  // hidden (locks, temporaries) excluded
  if (files.size() != expectedFiles)
    return QStringLiteral("%1 files in %2, expected %3").arg(files.size()).arg(folder).arg(expectedFiles);
  for (const QString& name : files) {
    const QString target = QDir(folder).absoluteFilePath(name);
    qsizetype renamed = -1;
    for (qsizetype k = 0; k < calls.size(); ++k)
      if (calls[k].kind == Call::Rename && calls[k].target == target) renamed = k;
    if (renamed < 0) return name + " was not renamed into place";
    const QString temporary = calls[renamed].path;
    bool fileSynced = false, folderSynced = false;
    for (qsizetype k = 0; k < renamed; ++k) fileSynced |= calls[k].kind == Call::Fsync && calls[k].path == temporary;
    for (qsizetype k = renamed + 1; k < calls.size(); ++k)
      folderSynced |= calls[k].kind == Call::Fsync && calls[k].path == QDir(folder).absolutePath();
    if (!fileSynced) return name + ": its temporary " + temporary + " was not fsynced before the rename";
    if (!folderSynced) return name + ": the folder was not fsynced after the rename";
  }
  return {};
}

}  // namespace

class TestCliDurableWrites : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir scratch_;
  /// A folder under the scratch one, by its real path (strace -y prints resolved paths).
  QString folder(const QString& name) {
    QDir(scratch_.path()).mkpath(name);
    return QFileInfo(scratch_.filePath(name)).canonicalFilePath();
  }

 private slots:
  void runOutputsAreFsyncedRenamedAndTheirFolderFsynced() {
    const QString out = folder(QStringLiteral("run"));
    const auto calls =
        tracedCalls({"run", paperScene(), "--controller", "all", "--quiet", "--out", out}, scratch_.path());
    const QString problem = durabilityProblem(calls, out, 5);  // four traces and summary.json
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

  void sweepTableAndInfoAreDurable() {
    const QString out = folder(QStringLiteral("sweep"));
    const auto calls =
        tracedCalls({"sweep", paperScene(), "--vary", "/controller/kp=1,2", "--jobs", "1", "--out", out}, scratch_.path());
    const QString problem = durabilityProblem(calls, out, 2);  // sweep.csv, sweep.json
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

  void stabilityTableIsDurable() {
    const QString out = folder(QStringLiteral("stability"));
    const auto calls = tracedCalls({"stability", paperScene(), "--kp", "1:4:3", "--kv", "0.01:0.05:3", "--out", out},
                                   scratch_.path());
    const QString problem = durabilityProblem(calls, out, 1);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

  void exportedModelsAreDurable() {
    const QString out = folder(QStringLiteral("export"));
    const auto calls = tracedCalls({"export", paperScene(), "--mjcf", out + "/arm.xml", "--urdf", out + "/arm.urdf"},
                                   scratch_.path());
    const QString problem = durabilityProblem(calls, out, 2);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

  void theCheckFailsWhenAFolderIsNotSynced() {
    // The checker itself: a trace with the rename but no folder fsync is caught.
    const QString out = folder(QStringLiteral("fake"));
    QFile file(out + "/a.csv");
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();
    const QList<Call> synced{{Call::Fsync, out + "/.a.csv.tmp-1", {}}, {Call::Rename, out + "/.a.csv.tmp-1", out + "/a.csv"}};
    QVERIFY(durabilityProblem(synced, out, 1).contains("folder was not fsynced"));
    const QList<Call> unsynced{{Call::Rename, out + "/.a.csv.tmp-1", out + "/a.csv"}, {Call::Fsync, out, {}}};
    QVERIFY(durabilityProblem(unsynced, out, 1).contains("was not fsynced before the rename"));
    QVERIFY(durabilityProblem(unsynced + QList<Call>{{Call::Fsync, out, {}}}, out, 1).contains("not fsynced before"));
    const QList<Call> whole{{Call::Fsync, out + "/.a.csv.tmp-1", {}}, {Call::Rename, out + "/.a.csv.tmp-1", out + "/a.csv"},
                            {Call::Fsync, out, {}}};
    QVERIFY(durabilityProblem(whole, out, 1).isEmpty());
  }
};

QTEST_GUILESS_MAIN(TestCliDurableWrites)
#include "test_cli_durable_writes.moc"
