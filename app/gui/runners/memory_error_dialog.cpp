// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/memory_error_dialog.hpp"

#include <QCoreApplication>
#include <QMessageBox>
#include <QPushButton>

#include <cmath>

#include "app/gui/runners/simulation_runner.hpp"
#include "posturelab/sim/run_memory.hpp"

namespace posturelab::gui {
namespace {

/// This file's translation context: lupdate reads a qualified Tr::tr("…") as a text of it.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(MemoryErrorDialog)
};

QString bytes(std::uint64_t value) { return QString::fromStdString(formatBytes(value)); }
QString binaryBytes(std::uint64_t value) { return QString::fromStdString(formatBinaryBytes(value)); }

/// The next value of the 1-2-5 series above `value` > 0.
double nextStep(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
    const double step = mantissa * decade;
    // a relative margin: 0.005 is the series' 5e-3, not below it by round-off
    if (step > value * (1.0 + 1e-9)) return step;
  }
  return 20.0 * decade;
}

}  // namespace

std::optional<double> fittingTimeStep(const Scene& scene, std::uint64_t limit) {
  if (!(scene.simulation.dt > 0.0) || !(scene.timing.duration > 0.0)) return std::nullopt;
  Scene trial = scene;
  for (double dt = nextStep(scene.simulation.dt); dt <= scene.timing.duration; dt = nextStep(dt)) {
    trial.simulation.dt = dt;
    if (estimateRunMemory(trial).total() <= limit) return dt;
  }
  return std::nullopt;
}

void showMemoryErrorDialog(QWidget* parent, const SimulationResult& result, std::uint64_t limit,
                           const std::function<void(double dt)>& useTimeStep) {
  const RunMemoryEstimate estimate = estimateRunMemory(result.scene);
  auto* box = new QMessageBox(QMessageBox::Warning, Tr::tr("Not simulated"),
                              Tr::tr("This run needs more memory than a run in the workbench may use."),
                              QMessageBox::Close, parent);
  const bool tooLarge = estimate.total() > limit;
  QString text = tooLarge ? Tr::tr("It needs ≈ %1 (a trace of %2 rows × %3 values); a run may use %4.")
                                .arg(bytes(estimate.total()))
                                .arg(estimate.traceRows)
                                .arg(estimate.traceColumns)
                                .arg(binaryBytes(limit))
                          : Tr::tr("The machine ran out of memory for it.");
  text += QStringLiteral("\n\n") +
          Tr::tr("Each row is one step: a larger Step dt (Properties ▸ Simulation), a shorter Duration T "
             "(Properties ▸ Timing) or fewer Links n (Properties ▸ Arm) makes the run smaller.");
  box->setInformativeText(text);
  box->setObjectName("memoryErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  if (const std::optional<double> dt = tooLarge ? fittingTimeStep(result.scene, limit) : std::nullopt) {
    QPushButton* use = box->addButton(Tr::tr("Use dt = %1 s").arg(*dt, 0, 'g', 6), QMessageBox::AcceptRole);
    use->setObjectName("useFittingTimeStep");
    box->setDefaultButton(use);
    QObject::connect(use, &QPushButton::clicked, box, [useTimeStep, value = *dt] { useTimeStep(value); });
  }
  box->open();
}

}  // namespace posturelab::gui
