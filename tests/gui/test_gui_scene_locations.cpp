// SPDX-License-Identifier: GPL-3.0-or-later
// Where the workbench looks for its scenes (app/gui/scene_locations.hpp): the order of the
// candidates, $POSTURELAB_SCENES_DIR first when it is a folder, the source tree's scenes/
// next in a build tree, the embedded copy of paper.json last; the startup scene is read from
// the folder found, and a broken paper.json there is reported with its path.

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include "app/gui/command_line.hpp"
#include "app/gui/resources.hpp"
#include "app/gui/scene_locations.hpp"
#include "posturelab/io/scene_json.hpp"
#include "support/file_bytes.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Sets or unsets one environment variable for its lifetime, then restores it.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, const QByteArray& value) : name_(name) {
    wasSet_ = qEnvironmentVariableIsSet(name);
    previous_ = qgetenv(name);
    qputenv(name, value);
  }
  ~ScopedVariable() {
    if (wasSet_)
      qputenv(name_, previous_);
    else
      qunsetenv(name_);
  }
  ScopedVariable(const ScopedVariable&) = delete;
  ScopedVariable& operator=(const ScopedVariable&) = delete;

 private:
  const char* name_;
  QByteArray previous_;
  bool wasSet_ = false;
};

bool copyFile(const QString& from, const QString& to) { return QFile::copy(from, to); }

using posturelab::testing::writeBytes;

QString sourceScenes() { return QDir::cleanPath(QStringLiteral(POSTURELAB_SCENES_DIR)); }

}  // namespace

class TestGuiSceneLocations : public QObject {
  Q_OBJECT

 private slots:
  void candidatesInOrder();
  void emptyVariableIsIgnored();
  void variableFolderWins();
  void missingVariableFolderFallsBack();
  void folderWithoutPaperUsesEmbeddedCopy();
  void startupSceneFromVariableFolder();
  void brokenInstalledSceneIsReported();
  void embeddedCopyMatchesSourceScene();
};

void TestGuiSceneLocations::candidatesInOrder() {
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  const ScopedVariable variable(kScenesDirVariable, folder.path().toLocal8Bit());
  const QStringList expected{
      QDir::cleanPath(folder.path()),
      QDir::cleanPath(QCoreApplication::applicationDirPath() + "/../share/posturelab/scenes"),
      sourceScenes(), QStringLiteral(":/scenes")};
  QCOMPARE(sceneDirectoryCandidates(), expected);
}

void TestGuiSceneLocations::emptyVariableIsIgnored() {
  const ScopedVariable variable(kScenesDirVariable, QByteArray());
  const QStringList candidates = sceneDirectoryCandidates();
  QCOMPARE(candidates.size(), 3);
  QCOMPARE(candidates.at(2), QStringLiteral(":/scenes"));
}

void TestGuiSceneLocations::variableFolderWins() {
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  QVERIFY(copyFile(sourceScenes() + "/paper.json", folder.filePath("paper.json")));
  const ScopedVariable variable(kScenesDirVariable, folder.path().toLocal8Bit());
  QCOMPARE(scenesDirectory(), QDir::cleanPath(folder.path()));
  QCOMPARE(defaultScenePath(), QDir::cleanPath(folder.filePath("paper.json")));
}

void TestGuiSceneLocations::missingVariableFolderFallsBack() {
  QTemporaryDir parent;
  QVERIFY(parent.isValid());
  const ScopedVariable variable(kScenesDirVariable, parent.filePath("absent").toLocal8Bit());
  // In a build tree nothing is installed beside the test executable.
  QVERIFY(!QFileInfo(sceneDirectoryCandidates().at(1)).exists());
  QCOMPARE(scenesDirectory(), sourceScenes());
  QCOMPARE(defaultScenePath(), sourceScenes() + "/paper.json");
}

void TestGuiSceneLocations::folderWithoutPaperUsesEmbeddedCopy() {
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  const ScopedVariable variable(kScenesDirVariable, folder.path().toLocal8Bit());
  QCOMPARE(scenesDirectory(), QDir::cleanPath(folder.path()));
  QCOMPARE(defaultScenePath(), QStringLiteral(":/scenes/paper.json"));
  const auto scene = loadStartupScene(QString());
  QVERIFY2(scene.ok(), scene.error().c_str());
  const auto paper = loadSceneFile((sourceScenes() + "/paper.json").toStdString());
  QVERIFY2(paper.ok(), paper.error().c_str());
  QVERIFY(*scene == *paper);
}

void TestGuiSceneLocations::startupSceneFromVariableFolder() {
  // A different scene under the name paper.json: what starts up is that one.
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  QVERIFY(copyFile(sourceScenes() + "/snake-30.json", folder.filePath("paper.json")));
  const auto snake = loadSceneFile((sourceScenes() + "/snake-30.json").toStdString());
  QVERIFY2(snake.ok(), snake.error().c_str());
  const auto paper = loadSceneFile((sourceScenes() + "/paper.json").toStdString());
  QVERIFY2(paper.ok(), paper.error().c_str());
  QVERIFY(!(*snake == *paper));
  const ScopedVariable variable(kScenesDirVariable, folder.path().toLocal8Bit());
  const auto scene = loadStartupScene(QString());
  QVERIFY2(scene.ok(), scene.error().c_str());
  QVERIFY(*scene == *snake);
}

void TestGuiSceneLocations::brokenInstalledSceneIsReported() {
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  QVERIFY(writeBytes(folder.filePath("paper.json"), "{ \"format\": \"posturelab-scene\""));
  const ScopedVariable variable(kScenesDirVariable, folder.path().toLocal8Bit());
  const auto scene = loadStartupScene(QString());
  QVERIFY(!scene.ok());
  QVERIFY2(QString::fromStdString(scene.error()).contains("paper.json"), scene.error().c_str());
}

void TestGuiSceneLocations::embeddedCopyMatchesSourceScene() {
  ensureResources();
  QFile embedded(QStringLiteral(":/scenes/paper.json"));
  QVERIFY(embedded.open(QIODevice::ReadOnly));
  QFile source(sourceScenes() + "/paper.json");
  QVERIFY(source.open(QIODevice::ReadOnly));
  QCOMPARE(embedded.readAll(), source.readAll());
}

QTEST_GUILESS_MAIN(TestGuiSceneLocations)
#include "test_gui_scene_locations.moc"
