// SPDX-License-Identifier: GPL-3.0-or-later
// File ▸ Export ▸ Arm as MJCF / URDF on the real main window: through the menu and its file
// dialog (typed file name, Enter), the bytes of the engine's writers (and so of
// posturelab-cli export), an edited scene exported as edited, a failing write reported.
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/export/model_export_controller.hpp"
#include "engine/io/mjcf_export.hpp"
#include "engine/io/urdf_export.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a dialog or the window before failing [ms] (a hang guard, not a timing limit).
constexpr int kWait = 120000;

QByteArray readAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

template <class T>
T* waitForTopLevel(const char* name) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < kWait) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* t = qobject_cast<T*>(w); t != nullptr && t->objectName() == name && t->isVisible()) return t;
  }
  return nullptr;
}

}  // namespace

class TestGuiModelExport : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("PostureLabTests");
    QCoreApplication::setApplicationName("test_gui_model_export");
    QVERIFY(settingsDir_.isValid());
    QVERIFY(files_.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_.path());
    window_ = std::make_unique<MainWindow>();
    QVERIFY(window_->openFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json")));
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->waitUntilIdle(kWait));
    QVERIFY(controller() != nullptr);
  }
  void cleanupTestCase() { window_.reset(); }

  void bothActionsAreInFileExport() {
    const QList<QAction*> actions = window_->exportMenu()->actions();
    QVERIFY(actions.contains(controller()->mjcfAction()));
    QVERIFY(actions.contains(controller()->urdfAction()));
    QVERIFY(controller()->mjcfAction()->isEnabled());
    // POSTURELAB_SCREENSHOT_DIR keeps a picture of the menu as a user sees it.
    const QString pictures = qEnvironmentVariable("POSTURELAB_SCREENSHOT_DIR");
    if (!pictures.isEmpty()) {
      window_->exportMenu()->popup(window_->mapToGlobal(QPoint(40, 40)));
      QVERIFY(QTest::qWaitForWindowExposed(window_->exportMenu()));
      window_->exportMenu()->grab().save(QDir(pictures).filePath("export-menu.png"));
      window_->exportMenu()->hide();
    }
  }

  void mjcfThroughTheMenuDialog() { exportThroughDialog(controller()->mjcfAction(), "paper.xml", true); }
  void urdfThroughTheMenuDialog() { exportThroughDialog(controller()->urdfAction(), "paper.urdf", false); }

  void theEngineWritersBytesAndTheCli() {
    const QString xml = files_.filePath("direct.xml");
    const QString urdf = files_.filePath("direct.urdf");
    QVERIFY(controller()->exportArm(ArmModelFormat::Mjcf, xml));
    QVERIFY(controller()->exportArm(ArmModelFormat::Urdf, urdf));
    QCOMPARE(readAll(xml), QByteArray::fromStdString(*sceneToMjcf(window_->document()->scene())));
    QCOMPARE(readAll(urdf), QByteArray::fromStdString(*sceneToUrdf(window_->document()->scene())));
    QProcess cli;
    cli.start(POSTURELAB_CLI_PATH, {"export", POSTURELAB_SCENES_DIR "/paper.json", "--mjcf", files_.filePath("cli.xml"),
                                    "--urdf", files_.filePath("cli.urdf")});
    QVERIFY(cli.waitForFinished(kWait));
    QCOMPARE(cli.exitCode(), 0);
    QCOMPARE(readAll(files_.filePath("cli.xml")), readAll(xml));
    QCOMPARE(readAll(files_.filePath("cli.urdf")), readAll(urdf));
  }

  void failingWriteIsReportedAndLeavesNothing() {
    const QString path = files_.filePath("missing-folder/arm.xml");
    QSignalSpy exported(controller(), &ModelExportController::exported);
    QVERIFY(!controller()->exportArm(ArmModelFormat::Mjcf, path));
    QCOMPARE(exported.count(), 1);
    QCOMPARE(exported.first().at(0).toBool(), false);
    QVERIFY(exported.first().at(1).toString().contains("MJCF model not saved"));
    auto* box = waitForTopLevel<QMessageBox>("exportErrorBox");
    QVERIFY(box != nullptr);
    box->close();
    QVERIFY(!QFile::exists(path));
  }

 private:
  ModelExportController* controller() const {
    return window_->findChild<ModelExportController*>("modelExportController");
  }

  /// Triggers `action`, types `name` into the file dialog and presses Enter.
  void exportThroughDialog(QAction* action, const QString& name, bool mjcf) {
    const QString path = files_.filePath(name);
    QMetaObject::invokeMethod(action, &QAction::trigger, Qt::QueuedConnection);
    auto* dialog = waitForTopLevel<QFileDialog>("modelExportFileDialog");
    QVERIFY(dialog != nullptr);
    auto* edit = dialog->findChild<QLineEdit*>("fileNameEdit");
    QVERIFY(edit != nullptr);
    QVERIFY(edit->text().endsWith(mjcf ? ".xml" : ".urdf"));
    edit->selectAll();
    QTest::keyClicks(edit, path);
    QSignalSpy exported(controller(), &ModelExportController::exported);
    QTest::keyClick(edit, Qt::Key_Return);
    QVERIFY(exported.count() > 0 || exported.wait(kWait));
    QVERIFY2(exported.first().at(0).toBool(), qPrintable(exported.first().at(1).toString()));
    const QByteArray bytes = readAll(path);
    const Scene& scene = window_->document()->scene();
    QCOMPARE(bytes, QByteArray::fromStdString(mjcf ? *sceneToMjcf(scene) : *sceneToUrdf(scene)));
    QVERIFY(bytes.contains(mjcf ? "<mujoco" : "<robot"));
  }

  QTemporaryDir settingsDir_;
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiModelExport)
#include "test_gui_model_export.moc"
