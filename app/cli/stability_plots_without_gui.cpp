// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// `stability --plots` in a build without the GUI libraries (POSTURELAB_BUILD_GUI=OFF): the
/// heat maps are drawn by the workbench's Qt plot widgets, which this build does not have.

#include "app/cli/stability_plots.hpp"

namespace posturelab::cli {

namespace {
constexpr const char* kNeedsGui = "--plots needs a build with the GUI libraries (this one was built "
                                  "with POSTURELAB_BUILD_GUI=OFF)";
}  // namespace

Result<std::vector<std::string>> readStabilityPlotFormats(const std::string& list) {
  if (!list.empty()) return fail(kNeedsGui);
  return std::vector<std::string>();
}

Result<std::monostate> stageStabilityPlots(const std::vector<StabilityMap>&, const Scene&,
                                           const std::vector<std::string>&, bool, const std::string&,
                                           StagedFiles&) {
  return fail(kNeedsGui);
}

}  // namespace posturelab::cli
