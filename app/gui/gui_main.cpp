// SPDX-License-Identifier: GPL-3.0-or-later
#include <QApplication>
#include <QDockWidget>
#include <QIcon>

#include <iostream>

#include "app/gui/command_line.hpp"
#include "app/gui/display_check.hpp"
#include "app/gui/document/autosave_recovery.hpp"
#include "app/gui/drag_measurement.hpp"
#include "app/gui/document/autosaver.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/monkey/monkey.hpp"
#include "app/gui/resources.hpp"
#include "app/gui/runtime_directory.hpp"
#include "app/gui/translations.hpp"

int main(int argc, char** argv) {
  using namespace posturelab::gui;
  // --help and --version need no display (help2man, shells on a headless machine).
  if (const auto answered = answerHelpOrVersion(argc, argv)) return *answered;
  if (const std::string message = missingDisplayMessage(argc, argv); !message.empty()) {
    std::cerr << message << "\n";
    return 1;
  }
  ensureRuntimeDirectory();
  QApplication app(argc, argv);
  QApplication::setApplicationName("PostureLab");
  QApplication::setOrganizationName("PostureLab");
  QApplication::setApplicationVersion(POSTURELAB_VERSION);
  // The desktop entry is installed as io.github.posturelab.PostureLab.desktop
  // (cmake/Packaging.cmake); the window manager matches windows to it by this id.
  QGuiApplication::setDesktopFileName(QStringLiteral("io.github.posturelab.PostureLab"));
  ensureResources();
  installTranslations(app);  // the desktop's language (LANGUAGE=de), before any window text
  QApplication::setWindowIcon(QIcon(":/icons/posturelab.svg"));

  const auto options = parseCommandLine(QApplication::arguments());
  if (!options) {
    std::cerr << "posturelab: " << options.error() << "\n";
    return kExitBadScene;
  }
  if (!options->screenshotPath.isEmpty()) {
    if (auto writable = checkScreenshotPath(options->screenshotPath); !writable) {
      std::cerr << "posturelab: " << writable.error() << "\n";
      return kExitBadScene;
    }
  }
  applyPaletteChoice(options->palette);
  const auto scene = loadStartupScene(options->scenePath);
  if (!scene) {
    std::cerr << "posturelab: " << scene.error() << "\n";
    return kExitBadScene;
  }

  MainWindow window;
  window.setScene(*scene, options->scenePath);
  if (options->measureDrag) {
    window.resize(1600, 1000);
    window.show();
    DragMeasureOptions measure;
    measure.seconds = options->dragSeconds;
    measure.compare = options->compare;
    DragMeasurement measured;
    measured.scene = options->scenePath.toStdString();
    if (auto done = measureDrag(window, measure, measured); !done) {
      std::cerr << "posturelab: --measure-drag: " << done.error() << "\n";
      return kExitNoAnswer;
    }
    std::cout << toJson(measured) << std::endl;
    return measured.frames > 0 ? 0 : kExitNoAnswer;
  }
  if (!options->screenshotPath.isEmpty()) {
    window.resize(options->windowSize);
    window.show();
    if (auto* dock = window.findChild<QDockWidget*>(dockObjectName(options->shownDock))) dock->raise();
    return takeScreenshot(window, options->screenshotPath);
  }
  if (options->monkeySeed) {
    window.resize(1280, 800);
    window.show();
    MonkeyOptions monkey;
    monkey.seed = *options->monkeySeed;
    monkey.seconds = options->monkeySeconds;
    monkey.logPath = options->monkeyLog;
    const int code = runMonkey(window, monkey);
    window.autosaver()->endSession();  // the monkey's edits are not for recovery
    return code;
  }
  window.show();
  // Autosaves of a workbench that did not end cleanly: Recover, Discard or Later (only here,
  // never in the scripted modes above).
  offerAutosaveRecovery(window);
  return QApplication::exec();
}
