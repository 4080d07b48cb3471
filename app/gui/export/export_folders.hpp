// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Where every export dialog starts: the folder the user last exported that kind of file to
/// (kept in QSettings under "exportFolders/<kind>", so it survives a restart), or — for a kind
/// never exported, or a folder since removed — the open scene's folder, else the home folder.
/// The same rule for all exports.

#include <QString>

namespace posturelab::gui {

/// What is exported; each kind remembers its own folder.
enum class ExportKind { WorkspaceImage, Trace, Animation, Plots, ArmModel };

/// The folder an export dialog of `kind` starts in. `sceneFile`: the open scene's path (empty
/// for an unsaved scene).
QString exportFolder(ExportKind kind, const QString& sceneFile);

/// Remembers `folder` (an existing folder) as the last one `kind` was exported to.
void rememberExportFolder(ExportKind kind, const QString& folder);

/// The QSettings key of `kind` ("exportFolders/plots", …).
QString exportFolderKey(ExportKind kind);

}  // namespace posturelab::gui
