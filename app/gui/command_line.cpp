// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/command_line.hpp"

#include <iostream>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QPixmap>

#include "app/gui/main_window.hpp"
#include "app/gui/scene_locations.hpp"
#include "app/gui/simulation_runner.hpp"
#include "engine/io/scene_json.hpp"

namespace posturelab::gui {

namespace {

/// How long --screenshot waits for the simulation and the obstacle map [ms].
constexpr int kScreenshotWaitMilliseconds = 60000;

}  // namespace

Result<CommandLineOptions> parseCommandLine(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "CommandLine", "Workbench for curve-constrained hyper-redundant manipulators"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(
      "screenshot",
      QCoreApplication::translate("CommandLine",
                                  "Open the scene, run it to the end, save the window as FILE.png "
                                  "and exit (works with QT_QPA_PLATFORM=offscreen)."),
      "FILE.png");
  parser.addOption(screenshot);
  parser.addPositionalArgument(
      "SCENE", QCoreApplication::translate("CommandLine", "Scene file (default: the paper scene)."),
      "[SCENE]");
  if (!parser.parse(arguments)) return fail(parser.errorText().toStdString());
  if (parser.isSet("help")) parser.showHelp(0);
  if (parser.isSet("version")) parser.showVersion();
  const QStringList scenes = parser.positionalArguments();
  if (scenes.size() > 1)
    return fail("expected at most one scene file, got " + std::to_string(scenes.size()));
  CommandLineOptions options;
  if (!scenes.isEmpty()) options.scenePath = scenes.front();
  options.screenshotPath = parser.value(screenshot);
  if (parser.isSet(screenshot) && options.screenshotPath.isEmpty())
    return fail("--screenshot: needs a file name");
  return options;
}

Result<Scene> loadStartupScene(const QString& path) {
  if (!path.isEmpty()) {
    const std::string file = QFileInfo(path).absoluteFilePath().toStdString();
    Result<Scene> scene = loadSceneFile(file);
    if (scene) {
      if (auto fits = checkWorkbenchMemory(*scene); !fits) return fail(file + ": " + fits.error());
    }
    return scene;
  }
  const QString file = defaultScenePath();
  if (!file.startsWith(':')) return loadSceneFile(file.toStdString());
  QFile embedded(file);
  if (embedded.open(QIODevice::ReadOnly)) {
    const QByteArray text = embedded.readAll();
    return parseScene(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
  }
  return Scene::paperDefaults();
}

int takeScreenshot(MainWindow& window, const QString& file) {
  if (!window.waitUntilIdle(kScreenshotWaitMilliseconds)) {
    std::cerr << "posturelab: --screenshot: the simulation did not finish within "
              << kScreenshotWaitMilliseconds / 1000 << " s\n";
    return kExitNoAnswer;
  }
  window.showPlaybackEnd();
  QCoreApplication::processEvents();
  const QPixmap shot = window.grab();
  if (shot.isNull() || !shot.save(file, "PNG")) {
    std::cerr << "posturelab: --screenshot: cannot write " << file.toStdString() << "\n";
    return kExitBadScene;
  }
  return 0;
}

Result<std::monostate> checkScreenshotPath(const QString& file) {
  const QFileInfo info(file);
  const QFileInfo folder(info.absolutePath());
  const std::string name = file.toStdString();
  if (!folder.isDir()) return fail("--screenshot: " + name + ": the folder " + folder.filePath().toStdString() + " does not exist");
  if (!folder.isWritable()) return fail("--screenshot: " + name + ": the folder is not writable");
  if (info.exists() && (!info.isFile() || !info.isWritable()))
    return fail("--screenshot: " + name + ": exists and is not a writable file");
  return std::monostate{};
}

}  // namespace posturelab::gui
