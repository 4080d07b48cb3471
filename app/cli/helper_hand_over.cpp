// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// posturelab-cli's hand-over of a command line with figures, or `plan`, to posturelab-cli-full (see
/// helper_hand_over.hpp): execv, so that the helper keeps the process id, the standard streams
/// (a scene on standard input included, unread) and gives the exit status.

#include "app/cli/helper_hand_over.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "app/cli/cli.hpp"

namespace posturelab::cli {
namespace {

/// The helper's path: beside this program, else in the installed libexec folder; empty when
/// this program's own path cannot be read.
std::filesystem::path helperPath() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path folder = self.parent_path();
  const std::filesystem::path beside = folder / kHelperName;
  if (std::filesystem::exists(beside, error)) return beside;
  return (folder / POSTURELAB_HELPER_RELATIVE_DIR / kHelperName).lexically_normal();
}

}  // namespace

std::optional<int> handOverToHelper(const std::vector<std::string>& args, std::ostream& err) {
  const std::filesystem::path helper = helperPath();
  if (helper.empty()) {
    err << "posturelab-cli: figures and plans are made by " << kHelperName
        << ", which cannot be found (/proc/self/exe is not readable)\n";
    return kExitFailure;
  }
  const std::string program = helper.string();
  std::vector<char*> argv;
  argv.reserve(args.size() + 2);
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  err.flush();
  ::execv(program.c_str(), argv.data());
  const int error = errno;
  err << "posturelab-cli: figures and plans are made by " << program << ", which cannot be started ("
      << std::strerror(error) << ")";
  // Not there at all: posturelab-cli is installed without the workbench's package, which holds
  // the helper (cmake/Packaging.cmake).
  if (error == ENOENT) {
    err << "; it is in the package " << kHelperPackage << " (apt install " << kHelperPackage << ")";
  }
  err << "\n";
  return kExitFailure;
}

}  // namespace posturelab::cli
