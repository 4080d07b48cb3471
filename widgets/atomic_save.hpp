// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's saves and exports, through the engine's one atomic writer
/// (engine/core/atomic_file.hpp: temporary in the same folder, fsync, rename, fsync of the
/// folder). A figure or image is rendered into memory first and then written in one piece, so a
/// failed write (full disk, missing folder) leaves the old file as it was and says why.

#include <QByteArray>
#include <QString>

#include <variant>

#include "posturelab/core/atomic_file.hpp"
#include "posturelab/core/result.hpp"

namespace posturelab::widgets {

/// Writes `bytes` to `path` atomically; the error names the path and the reason.
Result<std::monostate> saveBytesAtomically(const QString& path, const QByteArray& bytes);

/// Stages `bytes` for `path` in `files` (committed together with the others).
Result<std::monostate> stageBytes(StagedFiles& files, const QString& path, const QByteArray& bytes);

}  // namespace posturelab::widgets
