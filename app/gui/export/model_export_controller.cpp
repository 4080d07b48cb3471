// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/model_export_controller.hpp"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>

#include "app/gui/export/export_folders.hpp"
#include "app/gui/main_window.hpp"
#include "posturelab/io/mjcf_export.hpp"
#include "posturelab/io/urdf_export.hpp"
#include "widgets/atomic_save.hpp"

namespace posturelab::gui {
namespace {

/// How long status bar messages stay [ms] (as the main window's).
constexpr int kMessageMilliseconds = 8000;

}  // namespace

ModelExportController::ModelExportController(MainWindow* window) : QObject(window), window_(window) {
  setObjectName("modelExportController");
  window->exportMenu()->addSeparator();
  mjcf_ = new QAction(tr("Arm as &MJCF (MuJoCo)…"), this);
  mjcf_->setObjectName("exportMjcfAction");
  mjcf_->setStatusTip(tr("Save the arm and its obstacles as a MuJoCo model (hinge joints, masses, inertias, damping)"));
  connect(mjcf_, &QAction::triggered, this, [this] { showFileDialog(ArmModelFormat::Mjcf); });
  urdf_ = new QAction(tr("Arm as &URDF…"), this);
  urdf_->setObjectName("exportUrdfAction");
  urdf_->setStatusTip(tr("Save the arm as a URDF robot (revolute joints, masses, inertias, damping)"));
  connect(urdf_, &QAction::triggered, this, [this] { showFileDialog(ArmModelFormat::Urdf); });
  window->exportMenu()->addAction(mjcf_);
  window->exportMenu()->addAction(urdf_);
}

void ModelExportController::report(bool ok, const QString& message) {
  window_->statusBar()->showMessage(message, kMessageMilliseconds);
  if (!ok) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Export"), message, QMessageBox::Ok, window_);
    box->setObjectName("exportErrorBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
  emit exported(ok, message);
}

void ModelExportController::showFileDialog(ArmModelFormat format) {
  const QString scene = window_->document()->filePath();
  const QString folder = exportFolder(ExportKind::ArmModel, scene);
  const QString base = scene.isEmpty() ? QStringLiteral("arm") : QFileInfo(scene).completeBaseName().section('.', 0, 0);
  const bool mjcf = format == ArmModelFormat::Mjcf;
  auto* dialog = new QFileDialog(window_, mjcf ? tr("Export the arm as MJCF") : tr("Export the arm as URDF"),
                                 QDir(folder).filePath(base + (mjcf ? ".xml" : ".urdf")),
                                 mjcf ? tr("MuJoCo models (*.xml)") : tr("URDF robots (*.urdf)"));
  dialog->setObjectName("modelExportFileDialog");
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setOption(QFileDialog::DontUseNativeDialog);
  dialog->setDefaultSuffix(mjcf ? "xml" : "urdf");
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, this, [this, format](const QString& path) { exportArm(format, path); });
  dialog->open();
}

bool ModelExportController::exportArm(ArmModelFormat format, const QString& path) {
  const Scene& scene = window_->document()->scene();
  const bool mjcf = format == ArmModelFormat::Mjcf;
  const auto text = mjcf ? sceneToMjcf(scene) : sceneToUrdf(scene);
  const QString what = mjcf ? tr("MJCF model") : tr("URDF robot");
  if (!text) {
    report(false, tr("%1 not saved: %2").arg(what, QString::fromStdString(text.error())));
    return false;
  }
  const auto saved = widgets::saveBytesAtomically(path, QByteArray::fromStdString(*text));
  if (!saved) {
    report(false, tr("%1 not saved: %2").arg(what, QString::fromStdString(saved.error())));
    return false;
  }
  rememberExportFolder(ExportKind::ArmModel, QFileInfo(path).absolutePath());
  report(true, tr("Saved the arm as a %1 to %2").arg(what, path));
  return true;
}

}  // namespace posturelab::gui
