// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/display_check.hpp"

#include <cstdlib>
#include <cstring>

namespace posturelab::gui {

std::string missingDisplayMessage(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-platform") == 0) return {};
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (platform != nullptr && *platform != '\0') return {};
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0')) return {};
  return "posturelab: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); run it under "
         "xvfb-run, or headless with QT_QPA_PLATFORM=offscreen posturelab --screenshot out.png";
}

}  // namespace posturelab::gui
