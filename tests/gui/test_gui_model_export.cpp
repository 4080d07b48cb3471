// SPDX-License-Identifier: GPL-3.0-or-later
// File ▸ Export ▸ Arm as MJCF / URDF on the real main window: through the menu and its file
// dialog (typed file name, Enter), the bytes of the engine's writers (and so of
// posturelab-cli export), an edited scene exported as edited, a failing write reported.
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/export/model_export_controller.hpp"
#include "posturelab/io/mjcf_export.hpp"
#include "posturelab/io/urdf_export.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/top_level_widgets.hpp"
#include "support/file_bytes.hpp"
#include "widgets/properties_panel.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a dialog or the window before failing [ms] (a hang guard, not a timing limit).
constexpr int kWait = 120000;

using posturelab::testing::readBytes;

template <class T>
T* waitForTopLevel(const char* name) {
  return posturelab::testing::waitForTopLevel<T>(name, kWait);
}

}  // namespace

class TestGuiModelExport : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_model_export"));
    QVERIFY(files_.isValid());
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), QSize(), kWait);
    QVERIFY(window_ != nullptr);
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

  void editedSceneIsExportedAsEdited() {
    // One step up of the link mass in the properties panel (a key press), then both exports
    // through the menu: the writers' bytes of the edited scene, not of the file on disk.
    const Scene before = window_->document()->scene();
    auto* mass = qobject_cast<QDoubleSpinBox*>(window_->propertiesPanel()->editorFor("/arm/link_mass"));
    QVERIFY(mass != nullptr);
    const double oldMass = mass->value();
    mass->setFocus();
    QTest::keyClick(mass, Qt::Key_Up);
    QVERIFY(window_->waitUntilIdle(kWait));
    QVERIFY(window_->document()->isModified());
    const Scene& edited = window_->document()->scene();
    QVERIFY(edited.arm.definition.links.at(0).mass > oldMass);
    const QByteArray xml = exportThroughDialog(controller()->mjcfAction(), "edited.xml", true);
    const QByteArray urdf = exportThroughDialog(controller()->urdfAction(), "edited.urdf", false);
    QVERIFY(!xml.isEmpty() && !urdf.isEmpty());
    QVERIFY(xml != QByteArray::fromStdString(*sceneToMjcf(before)));
    QVERIFY(urdf != QByteArray::fromStdString(*sceneToUrdf(before)));
    // back to the file's scene for the tests that compare with posturelab-cli's export of it
    window_->document()->undoStack()->undo();
    QVERIFY(window_->waitUntilIdle(kWait));
    QVERIFY(!window_->document()->isModified());
  }

  void theEngineWritersBytesAndTheCli() {
    const QString xml = files_.filePath("direct.xml");
    const QString urdf = files_.filePath("direct.urdf");
    QVERIFY(controller()->exportArm(ArmModelFormat::Mjcf, xml));
    QVERIFY(controller()->exportArm(ArmModelFormat::Urdf, urdf));
    QCOMPARE(readBytes(xml), QByteArray::fromStdString(*sceneToMjcf(window_->document()->scene())));
    QCOMPARE(readBytes(urdf), QByteArray::fromStdString(*sceneToUrdf(window_->document()->scene())));
    QProcess cli;
    cli.start(POSTURELAB_CLI_PATH, {"export", POSTURELAB_SCENES_DIR "/paper.json", "--mjcf", files_.filePath("cli.xml"),
                                    "--urdf", files_.filePath("cli.urdf")});
    QVERIFY(cli.waitForFinished(kWait));
    QCOMPARE(cli.exitCode(), 0);
    QCOMPARE(readBytes(files_.filePath("cli.xml")), readBytes(xml));
    QCOMPARE(readBytes(files_.filePath("cli.urdf")), readBytes(urdf));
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

  /// Triggers `action`, types `name` into the file dialog and presses Enter; checks that the
  /// file holds the writer's bytes of the document's scene and returns them (empty on failure).
  QByteArray exportThroughDialog(QAction* action, const QString& name, bool mjcf) {
    QByteArray bytes;
    exportThroughDialog(action, name, mjcf, bytes);
    return bytes;
  }
  void exportThroughDialog(QAction* action, const QString& name, bool mjcf, QByteArray& written) {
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
    const QByteArray bytes = readBytes(path);
    const Scene& scene = window_->document()->scene();
    QCOMPARE(bytes, QByteArray::fromStdString(mjcf ? *sceneToMjcf(scene) : *sceneToUrdf(scene)));
    QVERIFY(bytes.contains(mjcf ? "<mujoco" : "<robot"));
    written = bytes;
  }

  testing::IsolatedSettings settings_;
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiModelExport)
#include "test_gui_model_export.moc"
