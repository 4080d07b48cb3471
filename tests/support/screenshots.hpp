// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the GUI tests: pictures for the documentation (docs/), taken only when
/// POSTURELAB_SCREENSHOT_DIR names a folder. Header-only.

#include <QCoreApplication>
#include <QString>
#include <QWidget>

namespace posturelab::testing {

/// Saves `widget` as it is drawn to $POSTURELAB_SCREENSHOT_DIR/`file` (PNG), after the pending
/// events; nothing without the variable.
inline void saveShot(QWidget* widget, const QString& file) {
  const QString dir = qEnvironmentVariable("POSTURELAB_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QCoreApplication::processEvents();
  widget->grab().save(dir + "/" + file, "PNG");
}

}  // namespace posturelab::testing
