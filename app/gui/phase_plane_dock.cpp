// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/phase_plane_dock.hpp"

#include <new>

#include <QVBoxLayout>

#include "posturelab/sim/scene_timing.hpp"
#include "widgets/phase_plane_plot.hpp"

namespace posturelab::gui {
namespace {

/// A waypoint drag's frames coalesce into one retiming per pass of the event loop.
constexpr int kDebounceMilliseconds = 0;

}  // namespace

PhasePlaneDock::PhasePlaneDock(QWidget* parent) : QWidget(parent), job_(kDebounceMilliseconds) {
  auto* layout = new QVBoxLayout(this);
  plot_ = new widgets::PhasePlanePlot;
  layout->addWidget(plot_, 1);
  setAccessibleName(tr("Phase plane"));
  setAccessibleDescription(tr("The time-optimal timing's speed along the path against the fastest speed the motors "
                              "allow at each point."));
  plot_->showExplanation(notTimeOptimal());
}

PhasePlaneDock::~PhasePlaneDock() = default;

QString PhasePlaneDock::notTimeOptimal() {
  return tr("No phase plane: the scene's timing is not time-optimal (Simulation ▸ Fastest timing makes it so).");
}

void PhasePlaneDock::setScene(const Scene& scene) {
  timeOptimal_ = scene.timing.profile == TimingProfile::TimeOptimal;
  if (!timeOptimal_) {
    job_.cancel();
    plot_->showExplanation(notTimeOptimal());
    return;
  }
  job_.request([this, scene](const JobContext& context) -> std::function<void()> {
    const auto retime = [&]() -> Result<TimeOptimalTiming> {
      try {
        return retimeScene(scene, kDefaultRetimeGrid, std::nullopt, RetimeDetail::WithPhasePlane);
      } catch (const std::bad_alloc&) {
        return fail(FailureKind::Memory, "out of memory while retiming the path");
      }
    };
    auto retimed = retime();
    if (context.control.cancelled()) return {};
    if (!retimed)
      return [this, message = QString::fromStdString(retimed.error())] {
        if (timeOptimal_) plot_->showExplanation(tr("No phase plane: %1").arg(message));
      };
    // A job cancelled just after its last check still delivers: the scene may have left the
    // time-optimal timing since, and then the explanation stays.
    return [this, timed = std::move(retimed).value()] {
      if (timeOptimal_) plot_->setPhasePlane(timed.phasePlane, timed.duration);
    };
  });
}

}  // namespace posturelab::gui
