// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/atomic_save.hpp"

#include <QDir>

#include <string>

namespace posturelab::widgets {
namespace {

std::string nativePath(const QString& path) { return QDir::toNativeSeparators(path).toStdString(); }
std::string bytesOf(const QByteArray& bytes) {
  return std::string(bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

}  // namespace

Result<std::monostate> saveBytesAtomically(const QString& path, const QByteArray& bytes) {
  return writeFileAtomically(nativePath(path), bytesOf(bytes));
}

Result<std::monostate> stageBytes(StagedFiles& files, const QString& path, const QByteArray& bytes) {
  return files.stage(nativePath(path), bytesOf(bytes));
}

}  // namespace posturelab::widgets
