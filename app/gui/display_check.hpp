// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Tells, before QApplication exists, whether Qt will find a display, so that a machine
/// without one gets a one-line explanation instead of Qt's platform-plugin abort.

#include <string>

namespace posturelab::gui {

/// Empty when a display is available (or a headless platform was chosen with
/// QT_QPA_PLATFORM / -platform); otherwise one line saying so and how to run headless.
std::string missingDisplayMessage(int argc, char** argv);

}  // namespace posturelab::gui
