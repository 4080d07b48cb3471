// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/command_line.hpp"

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <QStyle>
#include <QFile>
#include <QFileInfo>
#include <QPixmap>

#include "app/cli/help_formatter.hpp"
#include "app/cli/shell_completion.hpp"
#include "app/gui/document/workbench_retime.hpp"
#include "app/gui/export/workspace_image_export.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/scene_locations.hpp"
#include "app/gui/stability_dock.hpp"
#include "app/gui/runners/simulation_runner.hpp"
#include "posturelab/io/scene_json.hpp"
#include "widgets/view_palette.hpp"

namespace posturelab::gui {

namespace {

/// How long --screenshot waits for the simulation and the obstacle map [ms].
constexpr int kScreenshotWaitMilliseconds = 60000;

/// The workbench's command line on CLI11, in the help layout of posturelab-cli.
struct GuiCommandLine {
  CLI::App app{"PostureLab — workbench for curve-constrained hyper-redundant manipulators. "
               "Opens SCENE (default: the paper scene) in a window.",
               "posturelab"};
  std::string scene;
  std::string screenshot;
  CLI::Option* screenshotOption = nullptr;
  std::string palette = "system";
  std::string size = "1600x1000";
  std::string dock = "posture-space";
  CLI::Option* dockOption = nullptr;
  std::string measureScene;
  CLI::Option* measureOption = nullptr;
  bool compare = false;
  double seconds = 5.0;
  CLI::Option* secondsOption = nullptr;
  std::uint32_t monkeySeed = 0;
  CLI::Option* monkeyOption = nullptr;
  std::string monkeyLog;

  GuiCommandLine() {
    app.formatter(std::make_shared<cli::HelpFormatter>());
    app.set_help_flag("-h,--help", "print this help and exit");
    app.set_version_flag("--version", std::string("posturelab ") + POSTURELAB_VERSION,
                         "print the version and exit");
    app.add_option("SCENE", scene, "scene file (JSON; default: the paper scene)");
    screenshotOption =
        app.add_option("--screenshot", screenshot,
                       "open the scene, run it to the end, save the window as FILE.png and exit "
                       "(works with QT_QPA_PLATFORM=offscreen)")
            ->option_text("FILE.png");
    app.add_option("--palette", palette,
                   "colours: the desktop's (system), or light or dark on the Fusion style")
        ->check(CLI::IsMember({"system", "light", "dark"}))
        ->option_text("system|light|dark")
        ->capture_default_str();
    app.add_option("--size", size, "window size of --screenshot, WIDTHxHEIGHT pixels")
        ->option_text("WxH")
        ->capture_default_str();
    dockOption = app.add_option("--show-dock", dock, "with --screenshot: the tabbed dock to raise first")
                     ->check(CLI::IsMember({"posture-space", "properties", "stability", "phase-plane"}))
                     ->option_text("posture-space|properties|stability|phase-plane")
                     ->capture_default_str()
                     ->needs(screenshotOption);
    measureOption =
        app.add_option("--measure-drag", measureScene,
                       "drag the first obstacle of SCENE along a circle with mouse events, "
                       "print frames per second and latency as JSON and exit")
            ->option_text("SCENE")
            ->excludes(screenshotOption);
    app.add_flag("--compare", compare, "with --measure-drag: compare all controllers")->needs(measureOption);
    monkeyOption = app.add_option("--monkey", monkeySeed,
                                  "send random real events (clicks, drags, keys, menu actions, spin-box "
                                  "edits, undo storms, dock moves, resizes) for --seconds (default 60) and "
                                  "exit 0 only if nothing crashed, hung or warned (app/gui/monkey)")
                       ->option_text("SEED")
                       ->excludes(screenshotOption)
                       ->excludes(measureOption);
    app.add_option("--log", monkeyLog, "with --monkey: write every event to FILE (the seed replays them)")
        ->option_text("FILE")
        ->needs(monkeyOption);
    secondsOption = app.add_option("--seconds", seconds,
                                   "with --measure-drag: length of the drag (default 5); with --monkey: "
                                   "how long it runs (default 60)")
                        ->option_text("S")
                        ->check(CLI::PositiveNumber);
    app.footer(
        "Qt's own options (-platform NAME, -style NAME, -reverse, …) are accepted too. Without "
        "a display (neither DISPLAY nor WAYLAND_DISPLAY set) the workbench says so and exits "
        "1; run it under xvfb-run, or headless with QT_QPA_PLATFORM=offscreen. Exit status: 0 "
        "ok, 1 no display, 2 bad arguments or an invalid scene file, 3 a screenshot that "
        "could not be written.");
  }
};

}  // namespace

std::string commandLineHelp() { return GuiCommandLine().app.help(); }

QString dockObjectName(ShownDock dock) {
  switch (dock) {
    case ShownDock::PostureSpace: return QStringLiteral("postureSpaceDock");
    case ShownDock::Properties: return QStringLiteral("propertiesDock");
    case ShownDock::Stability: return QStringLiteral("stabilityDock");
    case ShownDock::PhasePlane: return QStringLiteral("phasePlaneDock");
  }
  return QStringLiteral("postureSpaceDock");
}

std::optional<int> answerHelpOrVersion(int argc, const char* const* argv) {
  if (argc == 3 && std::string(argv[1]) == "--completion") {  // for the build: not in --help
    const auto shell = cli::shellFromName(argv[2]);
    if (!shell) {
      std::cerr << "posturelab: --completion: unknown shell '" << argv[2] << "' (bash, zsh)\n";
      return 2;
    }
    std::cout << cli::completionScript(GuiCommandLine().app, "posturelab", *shell);
    return 0;
  }
  std::vector<std::string> words;
  for (int i = argc - 1; i >= 1; --i) words.emplace_back(argv[i]);
  GuiCommandLine line;
  try {
    line.app.parse(words);
  } catch (const CLI::CallForHelp&) {
    std::cout << line.app.help();
    return 0;
  } catch (const CLI::CallForVersion& version) {
    std::cout << version.what() << "\n";
    return 0;
  } catch (const CLI::ParseError&) {
    // Qt's options are unknown here; QApplication takes them out, then parseCommandLine judges.
  }
  return std::nullopt;
}

Result<CommandLineOptions> parseCommandLine(const QStringList& arguments) {
  std::vector<std::string> words;
  for (qsizetype i = arguments.size() - 1; i >= 1; --i) words.push_back(arguments[i].toStdString());
  GuiCommandLine line;
  try {
    line.app.parse(words);  // CLI11 takes the arguments last first
  } catch (const CLI::CallForHelp&) {
    std::cout << line.app.help();
    std::exit(0);
  } catch (const CLI::CallForVersion& version) {
    std::cout << version.what() << "\n";
    std::exit(0);
  } catch (const CLI::ParseError& error) {
    if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr && !line.app.remaining().empty()) {
      const std::string first = line.app.remaining().front();
      return fail(first.size() > 1 && first.front() == '-'
                      ? "unknown option " + first
                      : "expected at most one scene file, got '" + first + "' as well");
    }
    return fail(error.what());
  }
  CommandLineOptions options;
  options.scenePath = QString::fromStdString(line.scene);
  options.screenshotPath = QString::fromStdString(line.screenshot);
  if (line.screenshotOption->count() > 0 && options.screenshotPath.isEmpty())
    return fail("--screenshot: needs a file name");
  options.palette = line.palette == "dark"    ? PaletteChoice::Dark
                    : line.palette == "light" ? PaletteChoice::Light
                                              : PaletteChoice::System;
  const QStringList sides = QString::fromStdString(line.size).split(QLatin1Char('x'));
  bool wide = false, high = false;
  const int width = sides.size() == 2 ? sides[0].toInt(&wide) : 0;
  const int height = sides.size() == 2 ? sides[1].toInt(&high) : 0;
  if (!wide || !high || width < 320 || height < 240 || width > 8192 || height > 8192)
    return fail("--size: expected WIDTHxHEIGHT between 320x240 and 8192x8192, got '" + line.size + "'");
  options.windowSize = QSize(width, height);
  options.shownDock = line.dock == "properties"    ? ShownDock::Properties
                      : line.dock == "stability"   ? ShownDock::Stability
                      : line.dock == "phase-plane" ? ShownDock::PhasePlane
                                                   : ShownDock::PostureSpace;
  if (line.secondsOption->count() > 0 && line.measureOption->count() == 0 && line.monkeyOption->count() == 0)
    return fail("--seconds: only with --measure-drag or --monkey");
  if (line.monkeyOption->count() > 0) {
    options.monkeySeed = line.monkeySeed;
    options.monkeySeconds = line.secondsOption->count() > 0 ? line.seconds : 60.0;
    options.monkeyLog = QString::fromStdString(line.monkeyLog);
  }
  if (line.measureOption->count() > 0) {
    if (line.measureScene.empty()) return fail("--measure-drag: needs a scene file");
    if (!line.scene.empty()) return fail("--measure-drag takes the scene as its value, not a second scene '" + line.scene + "'");
    options.measureDrag = true;
    options.scenePath = QString::fromStdString(line.measureScene);
    options.compare = line.compare;
    options.dragSeconds = line.seconds;
  }
  return options;
}

void applyPaletteChoice(PaletteChoice choice) {
  if (choice == PaletteChoice::System) return;
  QApplication::setStyle(QStringLiteral("Fusion"));
  QApplication::setPalette(choice == PaletteChoice::Dark ? widgets::darkPalette()
                                                         : QApplication::style()->standardPalette());
}

Result<SceneFile> loadStartupScene(const QString& path) {
  if (!path.isEmpty()) {
    const std::string file = QFileInfo(path).absoluteFilePath().toStdString();
    Result<SceneFile> scene = readSceneFile(file, workbenchBeforeRetime());
    if (scene) {
      if (auto fits = checkWorkbenchMemory(scene->scene); !fits) return fail(file + ": " + fits.error());
    }
    return scene;
  }
  const QString file = defaultScenePath();
  if (!file.startsWith(':')) return readSceneFile(file.toStdString());
  QFile embedded(file);
  if (embedded.open(QIODevice::ReadOnly)) {
    const QByteArray text = embedded.readAll();
    return parseSceneFile(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
  }
  return SceneFile(Scene::paperDefaults());
}

int takeScreenshot(MainWindow& window, const QString& file) {
  if (!window.waitUntilIdle(kScreenshotWaitMilliseconds)) {
    std::cerr << "posturelab: --screenshot: the simulation did not finish within "
              << kScreenshotWaitMilliseconds / 1000 << " s\n";
    return kExitNoAnswer;
  }
  // The Stability dock's map is no part of waitUntilIdle: shown, it is waited for too (the
  // shot had an empty plot under a full progress bar).
  if (const auto* stability = window.findChild<StabilityDock*>(); stability != nullptr && stability->isVisible()) {
    QElapsedTimer waited;
    waited.start();
    QTimer wake;
    wake.start(kIdlePollMilliseconds);
    while (stability->isComputing() && waited.elapsed() < kScreenshotWaitMilliseconds)
      QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    if (stability->isComputing()) {
      std::cerr << "posturelab: --screenshot: the stability map did not finish within "
                << kScreenshotWaitMilliseconds / 1000 << " s\n";
      return kExitNoAnswer;
    }
  }
  window.showPlaybackEnd();
  QCoreApplication::processEvents();
  const QPixmap shot = window.grab();
  if (shot.isNull()) {
    std::cerr << "posturelab: --screenshot: cannot write " << file.toStdString() << " (nothing was rendered)\n";
    return kExitBadScene;
  }
  // Atomically and durably, as every other file the workbench writes.
  if (auto saved = savePngAtomically(shot.toImage(), file); !saved) {
    std::cerr << "posturelab: --screenshot: " << saved.error() << "\n";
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
