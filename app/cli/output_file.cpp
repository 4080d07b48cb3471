// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/output_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "app/cli/cli_options.hpp"

namespace posturelab::cli {

std::string extensionOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

Result<std::monostate> checkOutputFile(const std::string& path, const std::vector<std::string>& extensions) {
  const std::string extension = extensionOf(path);
  if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end()) {
    std::vector<std::string> dotted;
    for (const std::string& e : extensions) dotted.push_back("." + e);
    return fail("--out: '" + path + "' has " + (extension.empty() ? "no extension" : "the extension ." + extension) +
                "; the file is chosen by it (" + joinNames(dotted) + ")");
  }
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code error;
  if (!std::filesystem::exists(folder, error))
    return fail("--out: the folder '" + folder.string() + "' does not exist");
  if (!std::filesystem::is_directory(folder, error))
    return fail("--out: '" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return fail("--out: the folder '" + folder.string() + "' is not writable");
  if (std::filesystem::is_directory(path, error)) return fail("--out: '" + path + "' is a folder");
  return std::monostate{};
}

}  // namespace posturelab::cli
