// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the GUI tests: waiting for a dialog or box the window opens. Header-only.

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QWidget>

namespace posturelab::testing {

/// The visible top-level widget of type T named `name`, processing events while it waits, or
/// nullptr after `timeout` [ms] (a hang guard, not a timing limit).
template <class T>
T* waitForTopLevel(const char* name, int timeout) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < timeout) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* t = qobject_cast<T*>(w); t != nullptr && t->objectName() == name && t->isVisible()) return t;
  }
  return nullptr;
}

}  // namespace posturelab::testing
