// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// XDG_RUNTIME_DIR for Qt. Without it (headless runs, CI, `su`), Qt's QStandardPaths prints
/// "QStandardPaths: XDG_RUNTIME_DIR not set, defaulting to …" as the first line on stderr,
/// before anything PostureLab says; a script that reads the first line of a failure then reads
/// Qt's noise. Setting the variable to a private folder (mode 0700, ours) beforehand is what
/// Qt would do anyway, without the warning.

namespace posturelab::gui {

/// When XDG_RUNTIME_DIR is unset or empty: creates (or reuses) /tmp/runtime-<uid> with mode
/// 0700 owned by this user and sets XDG_RUNTIME_DIR to it. Leaves a set variable alone.
/// Call before the QApplication is made.
void ensureRuntimeDirectory();

}  // namespace posturelab::gui
