// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the GUI tests: a test never reads or writes the user's settings or files.
/// Header-only.

#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QString>
#include <QTemporaryDir>

namespace posturelab::testing {

/// This process's user-scope QSettings (native and INI formats) in a temporary folder that
/// lives as long as this object, and QStandardPaths in test mode.
class IsolatedSettings {
 public:
  /// Standard paths in test mode, organisation "PostureLabTests", application `application`
  /// (the QSettings file's name), and both settings formats pointed at the temporary folder.
  /// False, with nothing set, when the folder could not be made. Call it once a
  /// QCoreApplication exists (initTestCase or a test function).
  [[nodiscard]] bool install(const QString& application) {
    if (!folder_.isValid()) return false;
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("PostureLabTests"));
    QCoreApplication::setApplicationName(application);
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, folder_.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder_.path());
    return true;
  }

  /// The folder that holds the settings.
  QString path() const { return folder_.path(); }

 private:
  QTemporaryDir folder_;
};

}  // namespace posturelab::testing
