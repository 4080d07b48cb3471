// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Finishing a QSaveFile so that a failed write never replaces the old file. Qt 6.4's
/// QSaveFile::commit() does not report a failed flush of its write buffer: under a full disk
/// (or a file size limit) it renames the truncated temporary over the old file and returns
/// true. Every save in the app therefore ends through commitSaveFile, which flushes first.

#include <QByteArray>
#include <QString>

#include <variant>

#include "engine/core/result.hpp"

class QSaveFile;

namespace posturelab::widgets {

/// Flushes `file` and renames it over its target; on any failure the temporary is discarded,
/// the target is untouched and the message is "cannot write <path>: <reason>".
Result<std::monostate> commitSaveFile(QSaveFile& file);

/// Writes `bytes` to `path` through QSaveFile and commitSaveFile.
Result<std::monostate> saveBytesAtomically(const QString& path, const QByteArray& bytes);

}  // namespace posturelab::widgets
