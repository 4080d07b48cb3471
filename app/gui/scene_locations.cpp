// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/scene_locations.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "app/gui/resources.hpp"

namespace posturelab::gui {

namespace {

/// Where the install rules (cmake/Packaging.cmake) put the scenes, relative to the binaries.
constexpr const char* kInstalledScenesFromBinDir = "../share/posturelab/scenes";

}  // namespace

QStringList sceneDirectoryCandidates() {
  QStringList candidates;
  const QString overridden = qEnvironmentVariable(kScenesDirVariable);
  if (!overridden.isEmpty()) candidates << QDir::cleanPath(QDir(overridden).absolutePath());
  if (QCoreApplication::instance() != nullptr)
    candidates << QDir::cleanPath(
        QDir(QCoreApplication::applicationDirPath()).filePath(kInstalledScenesFromBinDir));
  candidates << QDir::cleanPath(QStringLiteral(POSTURELAB_SCENES_DIR));
  candidates << QString::fromLatin1(kEmbeddedScenesDir);
  return candidates;
}

QString scenesDirectory() {
  ensureResources();
  const QStringList candidates = sceneDirectoryCandidates();
  for (const QString& folder : candidates)
    if (QFileInfo(folder).isDir()) return folder;
  return QString::fromLatin1(kEmbeddedScenesDir);
}

QString defaultScenePath() {
  const QString inFolder = QDir(scenesDirectory()).filePath(kDefaultSceneName);
  if (QFileInfo::exists(inFolder)) return inFolder;
  return QDir(QString::fromLatin1(kEmbeddedScenesDir)).filePath(kDefaultSceneName);
}

}  // namespace posturelab::gui
