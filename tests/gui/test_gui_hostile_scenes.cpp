// SPDX-License-Identifier: GPL-3.0-or-later
// The workbench against hostile scene files (issue 14), offscreen: each is refused at File ▸
// Open through the same validation as the CLI (the load error box names the reason; the
// scene shown is unchanged), the largest accepted extents still draw, the headless program
// exits 2 for a --screenshot it cannot write and says so on its first stderr line.
#include <QtTest>

#include <QApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/document/scene_document.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure; not a timing limit [ms].
constexpr int kIdleWait = 60000;

QJsonObject paperObject() {
  QFile original(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"));
  if (!original.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(original.readAll()).object();
}

QJsonObject withArm(const char* key, const QJsonValue& value) {
  QJsonObject scene = paperObject();
  QJsonObject arm = scene["arm"].toObject();
  arm[key] = value;
  scene["arm"] = arm;
  return scene;
}

QJsonObject withObstacles(const QJsonArray& obstacles) {
  QJsonObject scene = paperObject();
  scene["obstacles"] = obstacles;
  return scene;
}

QJsonObject circle(double x, double y, double r) {
  return QJsonObject{{"type", "circle"}, {"center", QJsonArray{x, y}}, {"radius", r}};
}

}  // namespace

class TestGuiHostileScenes : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(files_.isValid() && settings_.install("test_gui_hostile_scenes"));
    window_ = testing::startupWindow(QSize(1200, 800), kIdleWait);
    QVERIFY(window_ != nullptr);
  }
  void cleanupTestCase() { window_.reset(); }

  void hostileScenesAreRefusedAtOpen_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("reason");
    auto json = [](const QJsonObject& o) { return QJsonDocument(o).toJson(QJsonDocument::Compact); };
    QTest::newRow("nested 100 000 deep") << (QByteArray(100000, '[') + QByteArray(100000, ']'))
                                         << "nested deeper than 256 levels";
    QTest::newRow("link length 1e-200") << json(withArm("link_length", 1e-200)) << "/arm/link_length: must be between";
    QTest::newRow("link length 1e300") << json(withArm("link_length", 1e300)) << "/arm/link_length: must be between";
    QTest::newRow("obstacle at 1e300") << json(withObstacles({circle(1e300, 0.0, 0.1)}))
                                       << "/obstacles/0/center/0: must be between";
    // One obstacle more than a scene may have, and the 100 000 (the parse is linear in
    // an array's length since the guard reads SAX events: 0.4 s release for 100 000).
    for (const int count : {10001, 100000}) {
      QJsonArray many;
      for (int k = 0; k < count; ++k) many.append(circle(0.5 + 1e-3 * (k % 100), 0.5 + 1e-3 * (k / 100 % 100), 1e-4));
      QTest::newRow(qPrintable(QString("%1 obstacles").arg(count)))
          << json(withObstacles(many)) << QString("/obstacles: at most 10000 entries (got %1)").arg(count);
    }
    QTest::newRow("100 000 links") << json(withArm("links", 100000)) << "needs ≈ 9.4 GB for the trace";
  }
  void hostileScenesAreRefusedAtOpen() {
    QFETCH(QByteArray, text);
    QFETCH(QString, reason);
    const Scene before = window_->document()->scene();
    const QString path = files_.filePath("hostile.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(text);
    file.close();
    QVERIFY(!window_->openFile(path));
    auto* box = window_->findChild<QMessageBox*>("loadErrorBox");
    QVERIFY(box != nullptr);
    QVERIFY2(box->informativeText().contains(reason), qPrintable(box->informativeText().left(300)));
    QVERIFY2(!box->informativeText().contains('\n'), qPrintable(box->informativeText().left(300)));
    box->close();
    QCoreApplication::processEvents();
    delete window_->findChild<QMessageBox*>("loadErrorBox");
    QVERIFY(window_->document()->scene() == before);
    QVERIFY(window_->waitUntilIdle(kIdleWait));
  }

  void largestAcceptedExtentsStillDraw() {
    // Obstacles at the coordinate bound and one that covers the whole view: accepted, and the
    // workbench becomes idle and paints (clipping, bounded grid loops).
    QJsonArray obstacles{circle(9999.0, -9999.0, 0.5), circle(0.0, 0.0, 9000.0),
                         QJsonObject{{"type", "box"}, {"center", QJsonArray{-9000.0, 9000.0}},
                                     {"size", QJsonArray{1000.0, 1000.0}}, {"angle", 999.0}}};
    QJsonObject scene = withObstacles(obstacles);
    const QString path = files_.filePath("far.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(QJsonDocument(scene).toJson());
    file.close();
    QVERIFY(window_->openFile(path));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    const QPixmap shot = window_->grab();
    QVERIFY(!shot.isNull());
  }

  void screenshotToAnUnwritablePathExitsTwoWithOneLine() {
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("QT_QPA_PLATFORM", "offscreen");
    environment.remove("XDG_RUNTIME_DIR");  // Qt's warning must not be the first line
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(POSTURELAB_GUI_PATH), {"--screenshot", files_.filePath("no/such/folder/shot.png")});
    QVERIFY(process.waitForFinished(kIdleWait));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 2);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    QVERIFY2(err.startsWith("posturelab: --screenshot: "), qPrintable(err));
    QCOMPARE(err.count('\n'), 1);
  }

  void hostileSceneOnTheCommandLineExitsTwo() {
    const QString path = files_.filePath("deep-cli.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(QByteArray(100000, '[') + QByteArray(100000, ']'));
    file.close();
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("QT_QPA_PLATFORM", "offscreen");
    environment.remove("XDG_RUNTIME_DIR");
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(POSTURELAB_GUI_PATH), {"--screenshot", files_.filePath("shot.png"), path});
    QVERIFY(process.waitForFinished(kIdleWait));
    QCOMPARE(process.exitCode(), 2);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    QVERIFY2(err.startsWith("posturelab: " + path + ": (document)") || err.startsWith("posturelab: " + path + ": /0"),
             qPrintable(err.left(300)));
    QVERIFY(err.contains("nested deeper than 256 levels"));
  }

 private:
  testing::IsolatedSettings settings_;
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiHostileScenes)
#include "test_gui_hostile_scenes.moc"
