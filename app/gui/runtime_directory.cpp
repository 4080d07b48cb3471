// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runtime_directory.hpp"

#include <cstdlib>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace posturelab::gui {

void ensureRuntimeDirectory() {
  const char* current = std::getenv("XDG_RUNTIME_DIR");
  if (current != nullptr && *current != '\0') return;
  const std::string folder = "/tmp/runtime-" + std::to_string(::getuid());
  ::mkdir(folder.c_str(), 0700);
  struct stat info {};
  // Only a folder of ours is used (another user could have made it first); Qt wants 0700.
  if (::lstat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode) || info.st_uid != ::getuid()) return;
  if ((info.st_mode & 0777) != 0700 && ::chmod(folder.c_str(), 0700) != 0) return;
  ::setenv("XDG_RUNTIME_DIR", folder.c_str(), 1);
}

}  // namespace posturelab::gui
