// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's command line: `posturelab [SCENE]`,
/// `posturelab --screenshot FILE.png [SCENE]` (docs/design.md section 4, "GUI from scripts") and
/// `posturelab --measure-drag SCENE [--compare] [--seconds S]` (app/gui/drag_measurement.hpp) and
/// `posturelab --monkey SEED [--seconds S] [--log FILE] [SCENE]` (app/gui/monkey/monkey.hpp).

#include <cstdint>
#include <optional>
#include <string>

#include <QSize>
#include <QString>
#include <QStringList>

#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::gui {

class MainWindow;

/// What the command line asks for.
/// --palette: the desktop's colours, or a fixed light or dark scheme on the Fusion style.
enum class PaletteChoice { System, Light, Dark };

/// --show-dock: the tabbed dock a --screenshot raises before it grabs the window (the right
/// area's tabs show one dock at a time; the posture space by default).
enum class ShownDock { PostureSpace, Properties, Stability, PhasePlane };

/// The object name of that dock in the main window ("phasePlaneDock").
QString dockObjectName(ShownDock dock);

struct CommandLineOptions {
  QString scenePath;       ///< scene file to open; empty: the paper scene
  QString screenshotPath;  ///< --screenshot FILE.png; empty: run interactively
  PaletteChoice palette = PaletteChoice::System;  ///< --palette system|light|dark
  QSize windowSize{1600, 1000};  ///< --size WxH [px] of the --screenshot window
  ShownDock shownDock = ShownDock::PostureSpace;  ///< --show-dock NAME (with --screenshot)
  /// --measure-drag SCENE: measure the drag loop on SCENE (then scenePath is SCENE too).
  bool measureDrag = false;
  bool compare = false;        ///< --compare (with --measure-drag)
  double dragSeconds = 5.0;    ///< --seconds S (with --measure-drag) [s]
  /// --monkey SEED: random real events (app/gui/monkey/monkey.hpp); empty: no monkey.
  std::optional<std::uint32_t> monkeySeed;
  double monkeySeconds = 60.0;  ///< --seconds S (with --monkey) [s]
  QString monkeyLog;            ///< --log FILE (with --monkey); empty: no log
};

/// Applies --palette to the application (Fusion style and darkPalette() for Dark, Fusion and
/// its standard palette for Light; nothing for System).
void applyPaletteChoice(PaletteChoice choice);

/// Answers `--help` / `-h` and `--version` on stdout before anything needs a display or a
/// QApplication (help2man and shells call them anywhere): the exit code (0) when the command
/// line asks for one of them, nothing otherwise. Qt's own options may be present.
/// `posturelab --completion bash|zsh` (alone) prints the shell completion script the build
/// installs (app/cli/shell_completion.hpp).
std::optional<int> answerHelpOrVersion(int argc, const char* const* argv);

/// The text `posturelab --help` prints (CLI11, 80 columns).
std::string commandLineHelp();

/// Parses the arguments (argv[0] first, Qt's own options already taken out by QApplication)
/// with CLI11. Fails with one line on an unknown option, a missing value or too many scenes.
Result<CommandLineOptions> parseCommandLine(const QStringList& arguments);

/// The scene the workbench starts with: the file `path`, or for an empty path the paper
/// scene defaultScenePath() (app/gui/scene_locations.hpp: $POSTURELAB_SCENES_DIR, the installed
/// share/posturelab/scenes beside the executable, the source tree's scenes/, else the copy
/// built into the resources). Fails with the loader's one-line message; a broken installed
/// paper.json is reported, not replaced by the embedded copy.
Result<SceneFile> loadStartupScene(const QString& path);

/// Exit codes, as posturelab-cli's (0 ok, 1 no answer, 2 bad input).
/// A scene, an option or a --screenshot path that cannot be used (the user's to fix).
inline constexpr int kExitBadScene = 2;
/// A simulation that never finished, or the machine ran out of memory.
inline constexpr int kExitNoAnswer = 1;

/// The --screenshot path can be written: its folder exists and is writable, and the file, if
/// it exists, is a writable regular file. Fails with one line naming the path.
Result<std::monostate> checkScreenshotPath(const QString& file);

/// The --screenshot run on a shown window with its scene loaded: waits for the simulation
/// (and the posture-space map, and the stability map when its dock is shown), sets playback
/// to the end, renders the window with QWidget::grab() and saves it as a PNG at `file`. Returns 0 on success, otherwise prints
/// one line on stderr and returns kExitNoAnswer (never finished) or kExitBadScene (the
/// file cannot be written).
int takeScreenshot(MainWindow& window, const QString& file);

}  // namespace posturelab::gui
