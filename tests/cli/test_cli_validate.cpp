// SPDX-License-Identifier: GPL-3.0-or-later
#include <QtTest>

#include <QProcess>
#include <QTemporaryDir>

#include "support/cli_process.hpp"

namespace {

/// Upper bound for one CLI run to finish; a hang fails the test instead of blocking CTest.
constexpr int kProcessWaitMs = 60000;

using Run = posturelab::testing::ProcessOutcome<QString>;

Run runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments, kProcessWaitMs);
}

QString writeScene(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (file.open(QIODevice::WriteOnly)) file.write(text);
  return path;
}

}  // namespace

class TestCliValidate : public QObject {
  Q_OBJECT
 private slots:
  void goodSceneExitsZeroWithOneLine() {
    const Run run = runCli({"validate", QString(POSTURELAB_SCENES_DIR) + "/paper.json"});
    QCOMPARE(run.code, 0);
    QVERIFY(run.err.isEmpty());
    QCOMPARE(run.out.count('\n'), 1);
    QVERIFY2(run.out.contains("Paper scenario") && run.out.contains("10 links") && run.out.contains("4 waypoints") &&
                 run.out.contains("feedforward") && run.out.contains("3 obstacles"),
             qPrintable(run.out));
  }

  void everyExampleSceneValidates() {
    const QStringList files = QDir(POSTURELAB_SCENES_DIR).entryList({"*.json"}, QDir::Files);
    QVERIFY(files.size() >= 4);
    for (const QString& file : files) {
      const Run run = runCli({"validate", QString(POSTURELAB_SCENES_DIR) + "/" + file});
      QVERIFY2(run.code == 0, qPrintable(file + ": " + run.err));
    }
  }

  void badSceneExitsTwoNamingTheKey() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = writeScene(dir, "bad.json", R"({"format": "posturelab-scene", "version": 1,
      "arm": {"links": 10, "link_length": 0.08, "link_mass": 0.3},
      "path": {"waypoints": [[0, 0, 0], [0.1, 0.2, 0.3], [0.4, 0.5]]}})");
    const Run run = runCli({"validate", path});
    QCOMPARE(run.code, 2);
    QVERIFY(run.out.isEmpty());
    QCOMPARE(run.err.count('\n'), 1);
    QVERIFY2(run.err.contains("/path/waypoints/2: expected 3 numbers, got 2"), qPrintable(run.err));
  }

  void unknownNameListsTheAcceptedOnes() {
    QTemporaryDir dir;
    const QString path = writeScene(dir, "bad.json", R"({"format": "posturelab-scene", "version": 1,
      "arm": {"links": 10, "link_length": 0.08, "link_mass": 0.3},
      "path": {"waypoints": [[0, 0, 0], [0.1, 0.2, 0.3]]}, "simulation": {"integrator": "leapfrog"}})");
    const Run run = runCli({"validate", path});
    QCOMPARE(run.code, 2);
    QVERIFY2(run.err.contains("/simulation/integrator") && run.err.contains("rk4"), qPrintable(run.err));
  }

  void malformedAndMissingFilesExitTwo() {
    QTemporaryDir dir;
    const Run malformed = runCli({"validate", writeScene(dir, "broken.json", "{\n\"format\": }")});
    QCOMPARE(malformed.code, 2);
    QVERIFY2(malformed.err.contains("line 2, column"), qPrintable(malformed.err));
    QCOMPARE(malformed.err.count('\n'), 1);
    const Run missing = runCli({"validate", dir.filePath("absent.json")});
    QCOMPARE(missing.code, 2);
    QVERIFY2(missing.err.contains("absent.json"), qPrintable(missing.err));
    QCOMPARE(missing.err.count('\n'), 1);
    const Run none = runCli({"validate"});
    QCOMPARE(none.code, 2);
    const Run option = runCli({"validate", "--frobnicate", dir.filePath("absent.json")});
    QCOMPARE(option.code, 2);
  }
};

QTEST_APPLESS_MAIN(TestCliValidate)
#include "test_cli_validate.moc"
