// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: posturelab-cli (or another program) run as a user runs it, a real process.
/// Header-only. A test that runs the CLI names POSTURELAB_CLI_PATH in its own source, so that
/// tests/CMakeLists.txt builds the CLI before it.

#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtGlobal>

#include <type_traits>

namespace posturelab::testing {

/// How long a test waits for one process [ms] before it ends the test: a hang guard, not a
/// timing limit.
inline constexpr int kProcessWait = 300000;

/// What a finished process gave: its exit code (−1 when it did not exit normally, a crash or
/// a signal), and its standard output and standard error as bytes (QByteArray) or as UTF-8
/// text (QString).
template <class Text>
struct ProcessOutcome {
  int code = -1;
  Text out, err;
};

/// Waits for the started `process` to finish and collects what it gave; a process that does
/// not finish within `timeout` [ms] ends the test (qFatal naming it).
template <class Text>
ProcessOutcome<Text> finishProcess(QProcess& process, int timeout = kProcessWait) {
  if (!process.waitForFinished(timeout)) qFatal("%s did not finish", qPrintable(process.program()));
  ProcessOutcome<Text> outcome;
  outcome.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  if constexpr (std::is_same_v<Text, QString>) {
    outcome.out = QString::fromUtf8(process.readAllStandardOutput());
    outcome.err = QString::fromUtf8(process.readAllStandardError());
  } else {
    outcome.out = process.readAllStandardOutput();
    outcome.err = process.readAllStandardError();
  }
  return outcome;
}

/// Runs `program` with `arguments` (in `workingDirectory` when it is not empty) to the end.
template <class Text>
ProcessOutcome<Text> runProcess(const QString& program, const QStringList& arguments, int timeout = kProcessWait,
                                const QString& workingDirectory = {}) {
  QProcess process;
  if (!workingDirectory.isEmpty()) process.setWorkingDirectory(workingDirectory);
  process.start(program, arguments);
  return finishProcess<Text>(process, timeout);
}

}  // namespace posturelab::testing
