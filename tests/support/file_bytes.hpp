// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: a file's bytes, read or written whole. Header-only.

#include <QByteArray>
#include <QFile>
#include <QIODevice>
#include <QString>

namespace posturelab::testing {

/// Every byte of the file `path`; empty when it cannot be opened.
inline QByteArray readBytes(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/// Writes `bytes` as the whole file `path` (not atomically); true when all were written.
inline bool writeBytes(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

}  // namespace posturelab::testing
