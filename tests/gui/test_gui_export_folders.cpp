// SPDX-License-Identifier: GPL-3.0-or-later
// Export dialogs start where the last export of the same kind went (kept in QSettings), else
// in the scene's folder, else home — the same rule for the workspace image, the trace, the
// animation, the plots and the arm model; and no export dialog mentions design documents.
#include <QtTest>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>

#include <memory>

#include "app/gui/export/export_dialogs.hpp"
#include "app/gui/export/export_folders.hpp"
#include "app/gui/export/plot_export_dialog.hpp"
#include "app/gui/export/plot_exporter.hpp"
#include "app/gui/export/view_export_controller.hpp"
#include "app/gui/main_window.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/top_level_widgets.hpp"

using namespace posturelab::gui;

namespace {

constexpr int kWait = 60000;

template <class T>
T* waitForTopLevel(const char* name) {
  return posturelab::testing::waitForTopLevel<T>(name, kWait);
}

/// Every label and line edit text of a dialog, joined.
QString dialogText(QWidget* dialog) {
  QStringList texts{dialog->windowTitle()};
  for (auto* label : dialog->findChildren<QLabel*>()) texts << label->text();
  for (auto* edit : dialog->findChildren<QLineEdit*>()) texts << edit->placeholderText();
  return texts.join('\n');
}

}  // namespace

class TestGuiExportFolders : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_export_folders"));
    QVERIFY(files_.isValid());
    QSettings().clear();
    QVERIFY(QDir(files_.path()).mkpath("scenes"));
    scene_ = files_.filePath("scenes/paper.plab.json");
    QVERIFY(QFile::copy(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), scene_));
  }

  void ruleForOneKind() {
    const QString sceneFolder = QFileInfo(scene_).absolutePath();
    QCOMPARE(exportFolder(ExportKind::Plots, QString()), QDir::homePath());
    QCOMPARE(exportFolder(ExportKind::Plots, scene_), sceneFolder);
    QVERIFY(QDir(files_.path()).mkpath("figures"));
    const QString figures = QDir(files_.filePath("figures")).absolutePath();
    rememberExportFolder(ExportKind::Plots, figures);
    QCOMPARE(exportFolder(ExportKind::Plots, scene_), figures);
    // each kind keeps its own folder
    QCOMPARE(exportFolder(ExportKind::Trace, scene_), sceneFolder);
    // a folder that is gone falls back to the scene's
    QVERIFY(QDir(figures).removeRecursively());
    QCOMPARE(exportFolder(ExportKind::Plots, scene_), sceneFolder);
    // a file or nothing is not remembered
    rememberExportFolder(ExportKind::Trace, scene_);
    QCOMPARE(exportFolder(ExportKind::Trace, scene_), sceneFolder);
    QSettings().clear();
  }

  void dialogsStartInTheLastFolderOfTheirKind() {
    const auto window = posturelab::testing::windowOnFile(scene_, QSize(1400, 900), kWait);
    QVERIFY(window != nullptr);
    auto* controller = window->findChild<ViewExportController*>("viewExportController");
    QVERIFY(controller != nullptr);
    const QString sceneFolder = QFileInfo(scene_).absolutePath();

    // never exported: every dialog starts in the scene's folder
    QMetaObject::invokeMethod(controller->workspaceImageAction(), &QAction::trigger, Qt::QueuedConnection);
    auto* image = waitForTopLevel<WorkspaceExportDialog>("workspaceExportDialog");
    QVERIFY(image != nullptr);
    QCOMPARE(QFileInfo(image->path()).absolutePath(), sceneFolder);
    QVERIFY(!dialogText(image).contains("DESIGN", Qt::CaseInsensitive));
    image->reject();

    // an image exported into `pictures` → the next image dialog starts there, the trace one not
    QVERIFY(QDir(files_.path()).mkpath("pictures"));
    const QString pictures = QDir(files_.filePath("pictures")).absolutePath();
    QVERIFY(controller->exportImage(QDir(pictures).filePath("arm.png"), WorkspaceImageOptions{}));
    QMetaObject::invokeMethod(controller->workspaceImageAction(), &QAction::trigger, Qt::QueuedConnection);
    image = waitForTopLevel<WorkspaceExportDialog>("workspaceExportDialog");
    QVERIFY(image != nullptr);
    QCOMPARE(QFileInfo(image->path()).absolutePath(), pictures);
    image->reject();

    QMetaObject::invokeMethod(controller->traceCsvAction(), &QAction::trigger, Qt::QueuedConnection);
    auto* trace = waitForTopLevel<TraceExportDialog>("traceExportDialog");
    QVERIFY(trace != nullptr);
    QCOMPARE(QFileInfo(trace->path()).absolutePath(), sceneFolder);
    const QString traceText = dialogText(trace);
    QVERIFY2(!traceText.contains("DESIGN", Qt::CaseInsensitive), qPrintable(traceText));
    QVERIFY(!traceText.contains("design doc", Qt::CaseInsensitive));
    trace->reject();

    // a trace exported into `data` → the trace dialog starts there next time
    QVERIFY(QDir(files_.path()).mkpath("data"));
    const QString data = QDir(files_.filePath("data")).absolutePath();
    QVERIFY(controller->exportTrace(0, QDir(data).filePath("run.csv")));
    QMetaObject::invokeMethod(controller->traceCsvAction(), &QAction::trigger, Qt::QueuedConnection);
    trace = waitForTopLevel<TraceExportDialog>("traceExportDialog");
    QVERIFY(trace != nullptr);
    QCOMPARE(QFileInfo(trace->path()).absolutePath(), data);
    trace->reject();

    QMetaObject::invokeMethod(controller->animationAction(), &QAction::trigger, Qt::QueuedConnection);
    auto* animation = waitForTopLevel<AnimationExportDialog>("animationExportDialog");
    QVERIFY(animation != nullptr);
    QCOMPARE(QFileInfo(animation->folder()).absolutePath(), sceneFolder);
    QVERIFY(!dialogText(animation).contains("DESIGN", Qt::CaseInsensitive));
    animation->reject();

    // the plots follow the same rule (they used to start in the Pictures folder)
    rememberExportFolder(ExportKind::Plots, data);
    QMetaObject::invokeMethod(window->plotExporter()->action(), &QAction::trigger, Qt::QueuedConnection);
    auto* plots = waitForTopLevel<PlotExportDialog>("plotExportDialog");
    QVERIFY(plots != nullptr);
    QCOMPARE(QDir(plots->choice().folder).absolutePath(), data);
    QVERIFY(!dialogText(plots).contains("DESIGN", Qt::CaseInsensitive));
    plots->reject();
    QCoreApplication::processEvents();
    // and it persists: the settings hold one folder per kind
    QCOMPARE(QSettings().value(exportFolderKey(ExportKind::WorkspaceImage)).toString(), pictures);
    QCOMPARE(QSettings().value(exportFolderKey(ExportKind::Trace)).toString(), data);
  }

 private:
  posturelab::testing::IsolatedSettings settings_;
  QTemporaryDir files_;
  QString scene_;
};

QTEST_MAIN(TestGuiExportFolders)
#include "test_gui_export_folders.moc"
