// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/workbench_retime.hpp"

#include <QCoreApplication>

#include "posturelab/control/time_optimal_scaling.hpp"

namespace posturelab::gui {

namespace {

/// This file's translation context.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(WorkbenchRetime)
};

}  // namespace

int workbenchRetimeLinks() {
  // The largest n with (2n + 1)²·N ≤ kWorkbenchRetimePairs.
  int links = 1;
  while (retimePairs(links + 1, kDefaultRetimeGrid) <= kWorkbenchRetimePairs) ++links;
  return links;
}

std::optional<QString> workbenchRetimeRefusal(const Scene& scene) {
  if (scene.timing.profile != TimingProfile::TimeOptimal) return std::nullopt;
  const int links = scene.links();
  if (retimePairs(links, kDefaultRetimeGrid) <= kWorkbenchRetimePairs) return std::nullopt;
  return Tr::tr("the workbench retimes a time-optimal path at every edit and times at most %1 links; "
                "this scene would have %2. Use fewer links or another timing profile, or posturelab-cli "
                "retime for the fastest timing")
      .arg(workbenchRetimeLinks())
      .arg(links);
}

BeforeRetime workbenchBeforeRetime() {
  return [](const Scene& scene) -> std::optional<std::string> {
    if (auto refusal = workbenchRetimeRefusal(scene)) return refusal->toStdString();
    return std::nullopt;
  };
}

}  // namespace posturelab::gui
