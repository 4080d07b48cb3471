// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli render (issue 25; a test_gui_ test for QImage), the real binary: the .mp4
// and .webm it writes open in FFmpeg's own demuxer (libavformat, not our writer) with the
// codec, pixel format, size and frame count asked for; .gif and .png are what they say; bad
// input is refused with exit 2 before anything is written; a failed write (render and report)
// is exit 1 and an interrupted render leaves nothing behind.
#include <QtTest/QtTest>

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>

#include "support/cli_process.hpp"
#include "support/file_bytes.hpp"
#include "support/file_size_limit.hpp"
#include "support/video_probe.hpp"

namespace {

using Outcome = posturelab::testing::ProcessOutcome<QString>;

Outcome runCli(const QStringList& arguments) {
  return posturelab::testing::runProcess<QString>(QStringLiteral(POSTURELAB_CLI_PATH), arguments);
}

QString paperScene() { return QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"); }

using posturelab::testing::probeVideo;

QStringList filesIn(const QString& folder) {
  return QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
}

}  // namespace

class TestGuiRenderVideo : public QObject {
  Q_OBJECT

 private slots:
  // 8 s at 10 fps: ⌊8·10⌋ + 1 = 81 frames; at --speed 2, 41.
  void videoOpensInFfmpeg_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("speed");
    QTest::addColumn<QString>("codec");
    QTest::addColumn<int>("frames");
    QTest::newRow("mp4") << "run.mp4" << "1" << "h264" << 81;
    QTest::newRow("webm") << "run.webm" << "1" << "vp9" << 81;
    QTest::newRow("mp4, twice as fast") << "fast.mp4" << "2" << "h264" << 41;
  }
  void videoOpensInFfmpeg() {
    QFETCH(QString, name);
    QFETCH(QString, speed);
    QFETCH(QString, codec);
    QFETCH(int, frames);
    QTemporaryDir dir;
    const QString out = dir.filePath(name);
    const Outcome result = runCli({"render", paperScene(), "--out", out, "--size", "320x240", "--fps", "10", "--speed", speed});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    QVERIFY2(result.err.isEmpty(), qPrintable(result.err));  // no encoder chatter
    const auto video = probeVideo(out);
    QVERIFY(video.opened);
    QCOMPARE(video.codec, codec);
    QCOMPARE(video.pixelFormat, QStringLiteral("yuv420p"));
    QCOMPARE(video.width, 320);
    QCOMPARE(video.height, 240);
    QCOMPARE(video.frames, frames);
    QCOMPARE(filesIn(dir.path()), QStringList{name});  // no temporary left
  }

  void allControllersSideBySide() {
    QTemporaryDir dir;
    const QString out = dir.filePath("all.mp4");
    const Outcome result = runCli({"render", paperScene(), "--out", out, "--controller", "all", "--size", "640x360", "--fps", "5"});
    QVERIFY2(result.code == 0, qPrintable(result.err));
    const auto video = probeVideo(out);
    QCOMPARE(video.width, 640);
    QCOMPARE(video.frames, 41);
  }

  void gifAndPng() {
    QTemporaryDir dir;
    QCOMPARE(runCli({"render", paperScene(), "--out", dir.filePath("run.gif"), "--size", "200x150", "--fps", "2"}).code, 0);
    QVERIFY(posturelab::testing::readBytes(dir.filePath("run.gif")).startsWith("GIF89a"));
    QCOMPARE(runCli({"render", paperScene(), "--out", dir.filePath("frame.png"), "--at", "4.2", "--size", "300x200"}).code, 0);
    const QImage frame(dir.filePath("frame.png"));
    QCOMPARE(frame.size(), QSize(300, 200));
  }

  void badInputIsRefused_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("needle");
    QTest::newRow("extension") << QStringList{"--out", "run.avi"} << "the extension .avi";
    QTest::newRow("size 0") << QStringList{"--out", "run.mp4", "--size", "0x0"} << "--size 0x0";
    QTest::newRow("odd size") << QStringList{"--out", "run.mp4", "--size", "321x240"} << "even sides";
    QTest::newRow("size text") << QStringList{"--out", "run.mp4", "--size", "big"} << "WIDTHxHEIGHT";
    QTest::newRow("fps") << QStringList{"--out", "run.mp4", "--fps", "500"} << "--fps 500";
    QTest::newRow("speed") << QStringList{"--out", "run.mp4", "--speed", "0"} << "--speed 0";
    QTest::newRow("png without --at") << QStringList{"--out", "frame.png"} << "--at T";
    QTest::newRow("--at with a video") << QStringList{"--out", "run.mp4", "--at", "1"} << "--at";
    QTest::newRow("no folder") << QStringList{"--out", "missing/run.mp4"} << "does not exist";
  }
  void badInputIsRefused() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, needle);
    QTemporaryDir dir;
    // --out names a file in the test's folder
    const int out = static_cast<int>(arguments.indexOf("--out")) + 1;
    arguments[out] = dir.filePath(arguments[out]);
    const Outcome result = runCli(QStringList{"render", paperScene()} + arguments);
    QCOMPARE(result.code, 2);
    QVERIFY2(result.err.contains(needle), qPrintable(result.err));
    QCOMPARE(result.err.count('\n'), 1);
    QVERIFY(filesIn(dir.path()).isEmpty());
  }

  // A write that fails (beyond `ulimit -f`, as on a full disk): exit 1 naming the file, and
  // nothing left, for the video and for the replay page.
  void failedWriteLeavesNothing_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::newRow("mp4") << QStringList{"render", paperScene(), "--out", "run.mp4"};
    QTest::newRow("html") << QStringList{"report", paperScene(), "--out", "run.html"};
  }
  void failedWriteLeavesNothing() {
    QFETCH(QStringList, arguments);
    QTemporaryDir dir;
    arguments[3] = dir.filePath(arguments[3]);
    Outcome result;
    {
      const posturelab::testing::FileSizeLimit limit(100 * 1024);  // the paper's files are larger
      QVERIFY(limit.installed());
      result = runCli(arguments);
    }
    QCOMPARE(result.code, 1);
    QVERIFY2(result.err.contains(QFileInfo(arguments[3]).fileName()), qPrintable(result.err));
    QVERIFY2(filesIn(dir.path()).isEmpty(), qPrintable(filesIn(dir.path()).join(", ")));
  }

  // Ctrl+C while frames are being encoded: exit 130 and no file, not even the temporary.
  void interruptLeavesNothing() {
    QTemporaryDir dir;
    QProcess process;
    process.start(QStringLiteral(POSTURELAB_CLI_PATH),
                  {"render", paperScene(), "--out", dir.filePath("long.mp4"), "--speed", "0.05", "--size", "640x360"});
    QVERIFY(process.waitForStarted());
    // the temporary appears once encoding has begun
    QTRY_VERIFY_WITH_TIMEOUT(!filesIn(dir.path()).isEmpty() || process.state() == QProcess::NotRunning, 120000);
    QVERIFY2(process.state() == QProcess::Running, "the render ended before it could be interrupted");
    ::kill(static_cast<pid_t>(process.processId()), SIGINT);
    const Outcome result = posturelab::testing::finishProcess<QString>(process);
    QCOMPARE(result.code, 130);
    QVERIFY2(filesIn(dir.path()).isEmpty(), qPrintable(filesIn(dir.path()).join(", ")));
  }
};

QTEST_GUILESS_MAIN(TestGuiRenderVideo)
#include "test_gui_render_video.moc"
