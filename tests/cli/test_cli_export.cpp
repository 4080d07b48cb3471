// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli export, the real binary: both files written atomically, the engine writers'
// bytes, bad input refused with nothing written.
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include "posturelab/io/mjcf_export.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/io/urdf_export.hpp"
#include "support/cli_process.hpp"
#include "support/file_bytes.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

using posturelab::testing::readBytes;

}  // namespace

class TestCliExport : public QObject {
  Q_OBJECT

 private slots:
  void writesBothFilesAsTheEngineDoes() {
    QTemporaryDir dir;
    const QString scene = QStringLiteral(POSTURELAB_SCENES_DIR "/snake-30.json");
    const Outcome result = runCli({"export", scene, "--mjcf", dir.filePath("snake.xml"), "--urdf", dir.filePath("snake.urdf")});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    const auto loaded = posturelab::loadSceneFile(scene.toStdString());
    QVERIFY(loaded);
    QCOMPARE(readBytes(dir.filePath("snake.xml")), QByteArray::fromStdString(*posturelab::sceneToMjcf(*loaded)));
    QCOMPARE(readBytes(dir.filePath("snake.urdf")), QByteArray::fromStdString(*posturelab::sceneToUrdf(*loaded)));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);  // no temporaries left
  }

  void badInputWritesNothing() {
    QTemporaryDir dir;
    Outcome result = runCli({"export", QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json")});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("--mjcf"), qPrintable(result.err));
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"format": "posturelab-scene", "version": 1, "arm": {"links": 0, "link_length": 0.1, "link_mass": 1}, "path": {"waypoints": [[0,0,0],[1,0,0]]}})");
    bad.close();
    result = runCli({"export", bad.fileName(), "--mjcf", dir.filePath("a.xml"), "--urdf", dir.filePath("a.urdf")});
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains("/arm/links"), qPrintable(result.err));
    // The second file cannot be written: neither is.
    result = runCli({"export", QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), "--mjcf", dir.filePath("b.xml"),
                     "--urdf", dir.filePath("missing/b.urdf")});
    QCOMPARE(result.code, 2);
    QVERIFY(!QFile::exists(dir.filePath("b.xml")));
    QVERIFY(!QFile::exists(dir.filePath("a.xml")));
  }
};

QTEST_APPLESS_MAIN(TestCliExport)
#include "test_cli_export.moc"
