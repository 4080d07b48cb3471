// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Who draws the figures and plans. posturelab-cli itself links neither Qt nor OMPL, so that
/// `run`, `sweep`, `validate`, `ik` and `fk` start like a small C++ program (their shared
/// libraries' loading and start-up code were most of a one-shot run); a command line that asks
/// for figures (any --plots or --plot-* option) or plans (`plan`) is handed, unchanged, to the
/// helper posturelab-cli-full: the same commands with the workbench's plot widgets and the
/// planner linked in. The helper, the workbench (help layout) and the tests' in-process runCli
/// do everything in process.
///
/// Where the helper is: beside the program (the build tree), else in the package's
/// libexec folder relative to it (POSTURELAB_HELPER_RELATIVE_DIR, e.g.
/// ../libexec/posturelab from /usr/bin).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace posturelab::cli {

/// The helper's file name.
inline constexpr const char* kHelperName = "posturelab-cli-full";
/// The Debian package that installs the helper (the workbench's, cmake/Packaging.cmake), which
/// posturelab-cli names when the helper is missing.
inline constexpr const char* kHelperPackage = "posturelab";

/// Whether the parsed `command` needs the helper: `plan`, `render` (frames drawn by the
/// workspace painter, encoded by FFmpeg), or any of --plots, --plot-size,
/// --plot-dpi, --plot-joint or --plot-log given.
bool needsHelper(const CLI::App& command);

/// Where a command line that needsHelper() runs. In process (the helper, the workbench, the
/// tests, a build without the GUI libraries, which refuses figures): nothing happens and the
/// result is empty. In posturelab-cli: the process becomes the helper with
/// the same arguments (`args` without the program name) and standard streams, so this
/// returns only when the helper cannot be started, with the exit status after one line on
/// `err` naming the helper and the reason.
std::optional<int> handOverToHelper(const std::vector<std::string>& args, std::ostream& err);

}  // namespace posturelab::cli
