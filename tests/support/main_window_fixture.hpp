// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper for the GUI tests: a main window on a scene, shown, exposed and idle (its runs
/// and maps done). Header-only. A test that uses it includes "app/gui/main_window.hpp" itself:
/// tests/CMakeLists.txt links the workbench library to a test that includes app/gui/ headers.
///
/// A failed step returns nullptr (or false) and says which step failed with qWarning, so that
/// the test's QVERIFY(window) fails with the reason in its output.

#include <QSize>
#include <QString>
#include <QTest>
#include <QtDebug>

#include <memory>

#include "app/gui/command_line.hpp"
#include "app/gui/main_window.hpp"
#include "posturelab/io/scene_file.hpp"

namespace posturelab::testing {

/// Whether the fixture activates the window once it is exposed (before the idle wait):
/// shortcuts and key events to the focus need the active window.
enum class Activation { Leave, Activate };

/// Resizes `window` to `size` (an invalid QSize(): keeps its own default size), shows it, waits
/// until it is exposed and idle; `idleWait` [ms] is a hang guard, not a timing limit.
[[nodiscard]] inline bool showUntilIdle(gui::MainWindow& window, QSize size, int idleWait,
                                        Activation activation = Activation::Leave) {
  if (size.isValid()) window.resize(size);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    qWarning("main window fixture: the window was never exposed");
    return false;
  }
  if (activation == Activation::Activate) {
    window.activateWindow();
    if (!QTest::qWaitForWindowActive(&window)) {
      qWarning("main window fixture: the window never became active");
      return false;
    }
  }
  if (!window.waitUntilIdle(idleWait)) {
    qWarning("main window fixture: the window was not idle after %d ms", idleWait);
    return false;
  }
  return true;
}

/// A main window on `scene` (setScene, untitled: no file), shown until idle; nullptr when a
/// step failed. A bare Scene converts to a SceneFile.
[[nodiscard]] inline std::unique_ptr<gui::MainWindow> windowOnScene(const SceneFile& scene, QSize size, int idleWait,
                                                                    Activation activation = Activation::Leave) {
  auto window = std::make_unique<gui::MainWindow>();
  window->setScene(scene, QString());
  if (!showUntilIdle(*window, size, idleWait, activation)) return nullptr;
  return window;
}

/// A main window on the startup scene a user gets without a file argument
/// (gui::loadStartupScene(""): the paper scene), shown until idle; nullptr when a step failed.
[[nodiscard]] inline std::unique_ptr<gui::MainWindow> startupWindow(QSize size, int idleWait,
                                                                    Activation activation = Activation::Leave) {
  const auto scene = gui::loadStartupScene(QString());
  if (!scene.ok()) {
    qWarning("main window fixture: no startup scene: %s", scene.error().c_str());
    return nullptr;
  }
  return windowOnScene(*scene, size, idleWait, activation);
}

/// A main window that opened the scene file `path` (MainWindow::openFile, before it is shown),
/// shown until idle; nullptr when a step failed.
[[nodiscard]] inline std::unique_ptr<gui::MainWindow> windowOnFile(const QString& path, QSize size, int idleWait) {
  auto window = std::make_unique<gui::MainWindow>();
  if (!window->openFile(path)) {
    qWarning("main window fixture: could not open %s", qPrintable(path));
    return nullptr;
  }
  if (!showUntilIdle(*window, size, idleWait)) return nullptr;
  return window;
}

}  // namespace posturelab::testing
