// SPDX-License-Identifier: GPL-3.0-or-later
// --progress, the real binary: run, stability, plan and sweep show one updating line on
// stderr — carriage returns between percentages that never go down, "100 %" and one final
// newline — and stdout is what it is without --progress. Without --progress and with stderr a
// pipe (not a terminal) nothing of it appears.
#include <QtTest/QtTest>

#include <QJsonDocument>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "support/cli_process.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QByteArray>;

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QByteArray>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

/// Checks the progress line of `phase` in `err`: "\r<phase>: NN %" updates, never decreasing,
/// the last 100 %, then exactly one newline. Empty string when it is right, else what is wrong.
QString checkProgressLine(const QByteArray& err, const QString& phase) {
  const QString text = QString::fromUtf8(err);
  const qsizetype start = text.indexOf('\r' + phase + ':');
  if (start < 0) return "no '\\r" + phase + ":' in stderr: " + text;
  const qsizetype end = text.indexOf('\n', start);
  if (end < 0) return "the progress line does not end with a newline";
  const QString line = text.mid(start, end - start);
  const QRegularExpression update("^\\r" + QRegularExpression::escape(phase) + ": +(\\d+) %$");
  int last = -1;
  for (const QString& piece : line.split('\r', Qt::SkipEmptyParts)) {
    const auto match = update.match('\r' + piece);
    if (!match.hasMatch()) return "not an update: '" + piece + "'";
    const int percent = match.captured(1).toInt();
    if (percent < last) return QString("went down from %1 to %2").arg(last).arg(percent);
    last = percent;
  }
  if (last != 100) return QString("ended at %1 %").arg(last);
  if (text.mid(end + 1).contains('\r')) return "more progress after the final newline";
  return {};
}

}  // namespace

class TestCliProgress : public QObject {
  Q_OBJECT

 private slots:
  void runShowsProgressOnStderrOnly() {
    const Outcome with = runCli({"run", paperScene(), "--json", "--progress"});
    QCOMPARE(with.code, 0);
    const QString problem = checkProgressLine(with.err, "run");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    // stdout: the one JSON document, nothing of the progress
    QVERIFY(!with.out.contains('\r') && !with.out.contains(" %"));
    QJsonParseError error;
    QJsonDocument::fromJson(with.out, &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    const Outcome without = runCli({"run", paperScene(), "--json"});
    QCOMPARE(without.code, 0);
    QVERIFY2(without.err.isEmpty(), without.err.constData());
    // the same document but for the wall-clock seconds
    const QRegularExpression seconds("\"sim_seconds\":\\s*[0-9.eE+-]+");
    QCOMPARE(QString::fromUtf8(with.out).replace(seconds, "T"), QString::fromUtf8(without.out).replace(seconds, "T"));
  }

  void quietRunStaysQuietUnlessAsked() {
    const Outcome quiet = runCli({"run", paperScene(), "--quiet"});
    QCOMPARE(quiet.code, 0);
    QVERIFY(quiet.err.isEmpty());
    QVERIFY(quiet.out.isEmpty());
    const Outcome asked = runCli({"run", paperScene(), "--quiet", "--progress"});
    QVERIFY(asked.out.isEmpty());
    const QString problem = checkProgressLine(asked.err, "run");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }

  void stabilityShowsProgress() {
    QTemporaryDir dir;
    const Outcome with = runCli({"stability", paperScene(), "--kp", "0.5:8:12", "--kv", "0.005:0.1:12", "--out",
                                 dir.filePath("a"), "--progress"});
    QCOMPARE(with.code, 0);
    const QString problem = checkProgressLine(with.err, "stability");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    const Outcome without = runCli({"stability", paperScene(), "--kp", "0.5:8:12", "--kv", "0.005:0.1:12", "--out",
                                    dir.filePath("b")});
    QCOMPARE(without.code, 0);
    QCOMPARE(with.out, without.out);
    QVERIFY(!without.err.contains('\r') && !without.err.contains(" %"));
  }

  void planShowsProgress() {
    const QStringList plan{"plan", paperScene(), "--goal-posture", "0.5", "0.3", "0.2", "--seed", "3"};
    const Outcome with = runCli(plan + QStringList{"--progress"});
    QCOMPARE(with.code, 0);
    const QString problem = checkProgressLine(with.err, "plan");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QJsonParseError error;
    QJsonDocument::fromJson(with.out, &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    QVERIFY(!with.out.contains('\r'));
    const Outcome without = runCli(plan);
    QCOMPARE(without.code, 0);
    QVERIFY(!without.err.contains('\r') && !without.err.contains(" %"));
  }

  void sweepShowsOneUpdatingLine() {
    QTemporaryDir dir;
    const Outcome with = runCli({"sweep", paperScene(), "--vary", "/controller/kp=1,2,4", "--out", dir.filePath("a"),
                                 "--progress"});
    QCOMPARE(with.code, 0);
    const QString problem = checkProgressLine(with.err, "sweep");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY(!with.out.contains('\r'));
    // without --progress (stderr a pipe): the per-second lines, no carriage returns
    const Outcome without = runCli({"sweep", paperScene(), "--vary", "/controller/kp=1,2,4", "--out", dir.filePath("b")});
    QCOMPARE(without.code, 0);
    QVERIFY(!without.err.contains('\r'));
    QCOMPARE(QString::fromUtf8(with.out).replace("/a/", "/b/"), QString::fromUtf8(without.out));
  }
};

QTEST_MAIN(TestCliProgress)
#include "test_cli_progress.moc"
