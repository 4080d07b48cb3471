// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/export_folders.hpp"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace posturelab::gui {

QString exportFolderKey(ExportKind kind) {
  switch (kind) {
    case ExportKind::WorkspaceImage: return QStringLiteral("exportFolders/workspaceImage");
    case ExportKind::Trace: return QStringLiteral("exportFolders/trace");
    case ExportKind::Animation: return QStringLiteral("exportFolders/animation");
    case ExportKind::Plots: return QStringLiteral("exportFolders/plots");
    case ExportKind::ArmModel: return QStringLiteral("exportFolders/armModel");
  }
  return QStringLiteral("exportFolders/other");
}

QString exportFolder(ExportKind kind, const QString& sceneFile) {
  const QString last = QSettings().value(exportFolderKey(kind)).toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  if (!sceneFile.isEmpty()) {
    const QString folder = QFileInfo(sceneFile).absolutePath();
    if (QFileInfo(folder).isDir()) return folder;
  }
  return QDir::homePath();
}

void rememberExportFolder(ExportKind kind, const QString& folder) {
  const QFileInfo info(folder);
  if (folder.isEmpty() || !info.isDir()) return;
  QSettings().setValue(exportFolderKey(kind), info.absoluteFilePath());
}

}  // namespace posturelab::gui
