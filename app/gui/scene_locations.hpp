// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Where the workbench finds its example scenes (and the default, paper.json) without the
/// source tree: an installed /usr/bin/posturelab uses /usr/share/posturelab/scenes.

#include <QString>
#include <QStringList>

namespace posturelab::gui {

/// Name of the environment variable that overrides the scene folder.
inline constexpr const char* kScenesDirVariable = "POSTURELAB_SCENES_DIR";
/// The copy of the default scene built into the resources (resources/posturelab.qrc).
inline constexpr const char* kEmbeddedScenesDir = ":/scenes";
/// File name of the default scene inside a scene folder.
inline constexpr const char* kDefaultSceneName = "paper.json";

/// The folders that may hold the example scenes, in the order they are tried:
/// $POSTURELAB_SCENES_DIR (when set and not empty), `<executable dir>/../share/posturelab/scenes`
/// (when a QCoreApplication exists), the compile-time POSTURELAB_SCENES_DIR (the source tree's
/// scenes/), then the embedded resource folder ":/scenes".
QStringList sceneDirectoryCandidates();

/// The example-scene folder: the first of sceneDirectoryCandidates() that exists as a folder
/// (":/scenes", which holds only paper.json, when none of the others does). A path starting
/// with ':' is a Qt resource, not a folder a file dialog can show.
QString scenesDirectory();

/// The default scene's file: scenesDirectory()/paper.json when that file exists, else the
/// embedded copy ":/scenes/paper.json".
QString defaultScenePath();

}  // namespace posturelab::gui
