// SPDX-License-Identifier: GPL-3.0-or-later
// No lost edit (app/gui/document/autosaver.hpp, autosave_recovery.hpp): a workbench in a child
// process (this executable with --edit-child: the real MainWindow) is edited through real key
// events, autosaves, and is killed with SIGKILL; a workbench started again offers the autosave,
// and Recover (a real click) gives back the edited scene, modified, marked "(recovered)", with
// an undo history that starts there. A running workbench's autosaves are never offered to
// another; Discard removes them; a clean save removes them; --screenshot never asks.
#include <QtTest/QtTest>

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>

#include <csignal>
#include <iostream>

#include "app/gui/document/autosave_recovery.hpp"
#include "app/gui/document/autosave_store.hpp"
#include "app/gui/document/autosaver.hpp"
#include "app/gui/main_window.hpp"
#include "posturelab/io/scene_json.hpp"
#include "support/main_window_fixture.hpp"
#include "widgets/properties_panel.hpp"

using namespace posturelab;

namespace {

/// A hang guard, not a timing limit [ms].
constexpr int kIdleWait = 120000;
/// What the child prints once its edits are autosaved.
constexpr const char* kReady = "AUTOSAVED";

/// The child: a workbench on the paper scene with a 1 s autosave, edited with real key presses
/// (Kp up three steps, Kv up two), which waits for the autosave to hold the edited scene, prints
/// that scene (one line of JSON) and kReady, and then runs until it is killed.
int runEditChild(const QString& settingsFolder) {
  QCoreApplication::setOrganizationName(QStringLiteral("PostureLabTests"));
  QCoreApplication::setApplicationName(QStringLiteral("autosave-child"));
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsFolder);
  QSettings().setValue(QStringLiteral("autosave/intervalSeconds"), 1);
  auto window = testing::startupWindow(QSize(1280, 720), kIdleWait, testing::Activation::Activate);
  if (!window) return 3;
  const std::string original = sceneToJson(window->document()->file());
  for (const auto& [key, presses] : {std::pair{"/controller/kp", 3}, std::pair{"/controller/kv", 2}}) {
    auto* editor = qobject_cast<QAbstractSpinBox*>(window->propertiesPanel()->editorFor(QString::fromLatin1(key)));
    if (editor == nullptr) return 4;
    editor->setFocus(Qt::TabFocusReason);
    for (int k = 0; k < presses; ++k) QTest::keyClick(editor, Qt::Key_Up);
  }
  if (!window->waitUntilIdle(kIdleWait) || window->document()->undoStack()->count() < 1) return 5;
  const std::string edited = sceneToJson(window->document()->file());
  if (edited == original) return 7;
  const QString autosaved = window->autosaver()->store().scenePath();
  const bool saved = QTest::qWaitFor(
      [&] {
        QFile file(autosaved);
        return QFile::exists(window->autosaver()->store().sidecarPath()) && file.open(QIODevice::ReadOnly) &&
               file.readAll().toStdString() == edited;
      },
      kIdleWait);
  if (!saved) return 6;
  QByteArray line = QByteArray::fromStdString(edited).toBase64();
  std::cout << line.constData() << "\n" << kReady << std::endl;
  return QApplication::exec();  // until SIGKILL
}

}  // namespace

class TestGuiAutosaveRecovery : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir scratch_;
  QString state() const { return scratch_.filePath("state"); }
  QString folder() const { return QDir(state()).filePath("posturelab/autosave"); }

  /// Starts the edit child; returns the edited scene it printed once autosaved (empty on failure).
  QByteArray startEditedChild(QProcess& child) {
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("XDG_STATE_HOME", state());
    environment.insert("QT_QPA_PLATFORM", "offscreen");
    child.setProcessEnvironment(environment);
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {"--edit-child", scratch_.filePath("child-settings")});
    if (!child.waitForStarted()) return {};
    QByteArray printed;
    while (!printed.contains(kReady)) {
      if (!child.waitForReadyRead(kIdleWait)) {
        qWarning("the edit child ended (exit %d) before it autosaved", child.exitCode());
        return {};
      }
      printed += child.readAllStandardOutput();
    }
    return QByteArray::fromBase64(printed.split('\n').front());
  }

  void kill(QProcess& child) {
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    child.waitForFinished(kIdleWait);
  }

 private slots:
  void initTestCase() {
    QVERIFY(scratch_.isValid());
    qputenv("XDG_STATE_HOME", state().toUtf8());  // this process's workbenches use it too
    QCOMPARE(gui::autosaveFolder(), folder());
  }

  void aKilledWorkbenchsEditsAreRecovered() {
    QProcess child;
    const QByteArray edited = startEditedChild(child);
    QVERIFY(!edited.isEmpty());
    // A running workbench's autosave is not offered to another one.
    QVERIFY(gui::claimOrphanedAutosaves(folder()).empty());
    kill(child);
    QCOMPARE(QDir(folder()).entryList({"*.plab.json"}, QDir::Files).size(), 1);

    auto window = testing::startupWindow(QSize(1280, 720), kIdleWait, testing::Activation::Activate);
    QVERIFY(window != nullptr);
    QVERIFY(!window->document()->isModified());
    QVERIFY(gui::offerAutosaveRecovery(*window));
    auto* box = window->findChild<QMessageBox*>("autosaveRecoveryBox");
    QVERIFY(box != nullptr);
    QTRY_VERIFY(box->isVisible());
    auto* recover = box->findChild<QPushButton*>("recoverButton");
    QVERIFY(recover != nullptr);
    QTest::mouseClick(recover, Qt::LeftButton);
    QVERIFY(window->waitUntilIdle(kIdleWait));
    QCOMPARE(QByteArray::fromStdString(sceneToJson(window->document()->file())), edited);
    QVERIFY(window->document()->isModified());
    QVERIFY2(window->windowTitle().contains("(recovered)"), qPrintable(window->windowTitle()));
    QCOMPARE(window->document()->undoStack()->count(), 0);
    // Undo has nothing to take back before the recovered state; it stays modified.
    QVERIFY(!window->document()->undoStack()->canUndo());
    // The old session's files are gone; this session's autosave holds the recovered scene.
    QCOMPARE(QDir(folder()).entryList({"*.plab.json"}, QDir::Files),
             QStringList{window->autosaver()->store().session() + ".plab.json"});
    // A clean save removes it.
    QVERIFY(window->saveFileAs(scratch_.filePath("saved.plab.json")));
    QVERIFY(!window->windowTitle().contains("(recovered)"));
    QCOMPARE(QDir(folder()).entryList({"*.json"}, QDir::Files), QStringList());
    window.reset();
    QCOMPARE(QDir(folder()).entryList(QDir::Files | QDir::Hidden), QStringList());  // the lock too
  }

  void discardRemovesAndLaterKeeps() {
    QProcess child;
    QVERIFY(!startEditedChild(child).isEmpty());
    kill(child);
    {
      auto window = testing::startupWindow(QSize(1280, 720), kIdleWait);
      QVERIFY(window != nullptr);
      auto* recovery = new gui::AutosaveRecovery(window.get());
      QVERIFY(recovery->offer(folder()));
      auto* later = window->findChild<QPushButton*>("laterButton");
      QVERIFY(later != nullptr);
      QTRY_VERIFY(later->isVisible());
      QTest::mouseClick(later, Qt::LeftButton);
      QVERIFY(!window->document()->isModified());
    }
    QCOMPARE(QDir(folder()).entryList({"*.plab.json"}, QDir::Files).size(), 1);  // kept for later
    auto window = testing::startupWindow(QSize(1280, 720), kIdleWait);
    QVERIFY(window != nullptr);
    QVERIFY(gui::offerAutosaveRecovery(*window));
    auto* discard = window->findChild<QPushButton*>("discardButton");
    QVERIFY(discard != nullptr);
    QTRY_VERIFY(discard->isVisible());
    QTest::mouseClick(discard, Qt::LeftButton);
    QVERIFY(!window->document()->isModified());
    QCOMPARE(QDir(folder()).entryList(QDir::Files | QDir::Hidden), QStringList());
  }

  void theScreenshotModeNeverAsks() {
    QProcess child;
    QVERIFY(!startEditedChild(child).isEmpty());
    kill(child);
    QProcess shot;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("XDG_STATE_HOME", state());
    environment.insert("QT_QPA_PLATFORM", "offscreen");
    shot.setProcessEnvironment(environment);
    shot.start(QStringLiteral(POSTURELAB_GUI_PATH), {"--screenshot", scratch_.filePath("shot.png")});
    QVERIFY(shot.waitForFinished(kIdleWait));
    QCOMPARE(shot.exitCode(), 0);
    QVERIFY(QFile::exists(scratch_.filePath("shot.png")));
    QCOMPARE(QDir(folder()).entryList({"*.plab.json"}, QDir::Files).size(), 1);  // still there
    QVERIFY(!gui::claimOrphanedAutosaves(folder()).empty());
    for (auto& orphan : gui::claimOrphanedAutosaves(folder())) orphan.store->end();
  }
};

int main(int argc, char** argv) {
  if (argc >= 3 && QByteArray(argv[1]) == "--edit-child") {
    QApplication app(argc, argv);
    return runEditChild(QString::fromLocal8Bit(argv[2]));
  }
  QApplication app(argc, argv);
  TestGuiAutosaveRecovery test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_autosave_recovery.moc"
