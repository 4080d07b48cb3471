// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/run_output_folder.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "posturelab/model/simulation_settings.hpp"

namespace posturelab::cli {
namespace {

constexpr ControllerType kControllers[] = {ControllerType::OpenLoop, ControllerType::Pd, ControllerType::Feedforward,
                                           ControllerType::ComputedTorque};
constexpr const char* kPlotExtensions[] = {"png", "pdf", "svg"};

/// ".<name>.tmp-<digits>" of a run-output name: what StagedFiles leaves when it is killed.
bool isStaleTemporary(const std::string& file, const std::set<std::string>& names) {
  if (file.size() < 2 || file[0] != '.') return false;
  const auto tmp = file.rfind(".tmp-");
  if (tmp == std::string::npos || tmp + 5 >= file.size()) return false;
  if (!std::all_of(file.begin() + static_cast<std::ptrdiff_t>(tmp) + 5, file.end(),
                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }))
    return false;
  return names.count(file.substr(1, tmp - 1)) > 0;
}

}  // namespace

std::set<std::string> runOutputNames() {
  std::set<std::string> names{"summary.json"};
  for (ControllerType c : kControllers) {
    const std::string controller(toString(c));
    names.insert("trace-" + controller + ".csv");
    for (const char* extension : kPlotExtensions) names.insert("torques-" + controller + "." + extension);
  }
  for (const char* extension : kPlotExtensions) {
    names.insert(std::string("errors.") + extension);
    names.insert(std::string("phase-plane.") + extension);
  }
  return names;
}

std::vector<std::string> removeStaleRunOutputs(const std::string& directory, const std::set<std::string>& written,
                                               std::vector<std::string>* failed) {
  const std::set<std::string> names = runOutputNames();
  std::vector<std::string> removed;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string file = entry.path().filename().string();
    const bool stale = (names.count(file) > 0 && written.count(file) == 0) || isStaleTemporary(file, names);
    if (!stale) continue;
    std::error_code symlinkError;
    if (!entry.is_regular_file(symlinkError) && !entry.is_symlink(symlinkError)) continue;
    std::error_code removeError;
    if (std::filesystem::remove(entry.path(), removeError))
      removed.push_back(file);
    else if (failed != nullptr)
      failed->push_back(file);
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace posturelab::cli
