// SPDX-License-Identifier: GPL-3.0-or-later
// Saving from the workbench when the write fails: a full disk (RLIMIT_FSIZE with SIGXFSZ
// ignored), a read-only folder (as root too: the save runs on the GUI thread with root's
// permission-overriding capabilities dropped) and a target whose parent is a regular file. Each time the old file keeps its bytes,
// no temporary file is left beside it, the document stays modified under its old name, and
// the message box "saveErrorBox" and the status bar name the file.

#include <sys/resource.h>

#include <memory>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "app/gui/main_window.hpp"
#include "app/gui/document/scene_commands.hpp"
#include "posturelab/io/scene_json.hpp"
#include "support/file_permissions_enforced.hpp"
#include "support/file_size_limit.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/file_bytes.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a simulation or a map before failing a test [ms] (not a timing limit:
/// it only turns a hang into a failure).
constexpr int kIdleWait = 30000;
/// The largest file the process may write while the disk is "full" [bytes]: far less than any
/// scene file, so the write of the new scene stops part-way.
constexpr rlim_t kFullDiskBytes = 16;

using posturelab::testing::readBytes;
using posturelab::testing::writeBytes;

/// Every entry of `folder` but . and .., hidden ones included (QSaveFile's temporary files).
QStringList entriesOf(const QString& folder) {
  return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                                QDir::Name);
}

}  // namespace

class TestGuiSaveFailure : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void cleanup();

  void fullDiskKeepsOldFile();
  void readOnlyFolderKeepsOldFile();
  void parentIsRegularFile();

 private:
  bool waitIdle() { return window_->waitUntilIdle(kIdleWait); }
  /// Saves the current scene to `path` (which must succeed), then edits the scene once.
  void saveThenEdit(const QString& path);
  /// One edit through the undo stack (adds a circle), so the document is modified.
  void edit();
  /// The failed save of `path` was reported: the box and the status bar name the file, the
  /// document is still modified and still belongs to `documentPath`.
  void checkReported(const QString& path, const QString& documentPath);

  testing::IsolatedSettings settings_;
  std::unique_ptr<QTemporaryDir> files_;
  std::unique_ptr<MainWindow> window_;
};

void TestGuiSaveFailure::initTestCase() {
  // Never touch the user's settings: test-mode paths, and QSettings in a temporary folder.
  QVERIFY(settings_.install("test_gui_save_failure"));
}

void TestGuiSaveFailure::init() {
  files_ = std::make_unique<QTemporaryDir>();
  QVERIFY(files_->isValid());
  window_ = testing::startupWindow(QSize(1200, 800), kIdleWait);
  QVERIFY(window_ != nullptr);
}

void TestGuiSaveFailure::cleanup() {
  window_.reset();
  files_.reset();
}

void TestGuiSaveFailure::edit() {
  const int count = static_cast<int>(window_->document()->scene().obstacles.size());
  Obstacle circle{CircleObstacle{Eigen::Vector2d(-0.4, 0.5), 0.03}, "added by the test"};
  window_->document()->undoStack()->push(
      new AddObstacleCommand(window_->document(), count, circle, "Add circle"));
  QVERIFY(waitIdle());
  QVERIFY(window_->document()->isModified());
  QVERIFY(window_->isWindowModified());
}

void TestGuiSaveFailure::saveThenEdit(const QString& path) {
  QVERIFY(window_->saveFileAs(path));
  QVERIFY(!window_->document()->isModified());
  edit();
}

void TestGuiSaveFailure::checkReported(const QString& path, const QString& documentPath) {
  const QString name = QFileInfo(path).fileName();
  auto* box = window_->findChild<QMessageBox*>("saveErrorBox");
  QVERIFY(box != nullptr);
  QVERIFY(box->isVisible());
  QVERIFY2(box->text().contains(name), qPrintable(box->text()));
  const QString status = window_->statusBar()->currentMessage();
  QVERIFY2(status.contains(name), qPrintable(status));
  QVERIFY(window_->document()->isModified());
  QVERIFY(window_->isWindowModified());
  QCOMPARE(window_->document()->filePath(), documentPath);
}

void TestGuiSaveFailure::fullDiskKeepsOldFile() {
  const QString folder = files_->filePath("full");
  QVERIFY(QDir().mkpath(folder));
  const QString path = QDir(folder).filePath("scene.plab.json");
  saveThenEdit(path);
  if (QTest::currentTestFailed()) return;
  const QByteArray before = readBytes(path);
  QVERIFY(!before.isEmpty());
  const std::string edited = sceneToJson(window_->document()->scene());
  QVERIFY(edited.size() > kFullDiskBytes);
  QVERIFY(QByteArray::fromStdString(edited) != before);

  bool saved = true;
  {
    const testing::FileSizeLimit fullDisk(kFullDiskBytes);
    QVERIFY(fullDisk.installed());
    saved = window_->saveFileAs(path);
  }
  // Qt 6.4's QSaveFile::commit() ignores a failed flush of its write buffer and would rename
  // the truncated temporary over the old file (a 1500-byte write under a 16-byte limit); the
  // save goes through the engine's atomic writer (widgets/atomic_save), which keeps the old file.
  QVERIFY(!saved);
  QCOMPARE(readBytes(path), before);
  QCOMPARE(entriesOf(folder), QStringList{"scene.plab.json"});
  checkReported(path, QFileInfo(path).absoluteFilePath());
  if (QTest::currentTestFailed()) return;

  // With room on the disk again the same save goes through.
  QVERIFY(window_->saveFileAs(path));
  QCOMPARE(readBytes(path), QByteArray::fromStdString(edited));
  QVERIFY(!window_->document()->isModified());
}

void TestGuiSaveFailure::readOnlyFolderKeepsOldFile() {
  const QString folder = files_->filePath("locked");
  QVERIFY(QDir().mkpath(folder));
  const QString path = QDir(folder).filePath("scene.plab.json");
  saveThenEdit(path);
  if (QTest::currentTestFailed()) return;
  const QByteArray before = readBytes(path);
  QVERIFY(!before.isEmpty());

  const QFileDevice::Permissions writable = QFile::permissions(folder);
  QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
  bool saved = true;
  bool enforced = false;
  {
    // the save writes on this (the GUI) thread
    const testing::FilePermissionsEnforced asAnyUser;
    enforced = asAnyUser.enforced();
    if (enforced) saved = window_->saveFileAs(path);
  }
  const QStringList entries = entriesOf(folder);
  QVERIFY(QFile::setPermissions(folder, writable));
  if (!enforced) QSKIP("cannot drop CAP_DAC_OVERRIDE on this thread: the folder would not be read-only");
  QVERIFY(!saved);
  QCOMPARE(readBytes(path), before);
  QCOMPARE(entries, QStringList{"scene.plab.json"});
  checkReported(path, QFileInfo(path).absoluteFilePath());
}

void TestGuiSaveFailure::parentIsRegularFile() {
  // "plain" is a file, so "plain/scene.plab.json" cannot be created by anyone, root included.
  const QString plain = files_->filePath("plain");
  const QByteArray plainBytes = "not a folder\n";
  QVERIFY(writeBytes(plain, plainBytes));
  edit();
  if (QTest::currentTestFailed()) return;
  const QString path = plain + "/scene.plab.json";

  QVERIFY(!window_->saveFileAs(path));
  QCOMPARE(readBytes(plain), plainBytes);
  QCOMPARE(entriesOf(files_->path()), QStringList{"plain"});
  checkReported(path, QString());
}

QTEST_MAIN(TestGuiSaveFailure)
#include "test_gui_save_failure.moc"
