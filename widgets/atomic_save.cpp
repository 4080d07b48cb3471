// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/atomic_save.hpp"

#include <QDir>
#include <QSaveFile>

namespace posturelab::widgets {
namespace {

Failure cannotWrite(const QSaveFile& file, const QString& reason) {
  return fail("cannot write " + QDir::toNativeSeparators(file.fileName()).toStdString() + ": " +
              reason.toStdString());
}

}  // namespace

Result<std::monostate> commitSaveFile(QSaveFile& file) {
  if (file.error() != QFileDevice::NoError || !file.flush()) {
    const QString reason = file.errorString();
    file.cancelWriting();
    return cannotWrite(file, reason);
  }
  if (!file.commit()) return cannotWrite(file, file.errorString());
  return std::monostate{};
}

Result<std::monostate> saveBytesAtomically(const QString& path, const QByteArray& bytes) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return cannotWrite(file, file.errorString());
  if (file.write(bytes) != bytes.size()) {
    const QString reason = file.errorString();
    file.cancelWriting();
    return cannotWrite(file, reason);
  }
  return commitSaveFile(file);
}

}  // namespace posturelab::widgets
