// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/memory_error_dialog.hpp"

#include <QCoreApplication>
#include <QMessageBox>

#include "app/gui/runners/simulation_runner.hpp"

namespace posturelab::gui {

void showMemoryErrorDialog(QWidget* parent, const SimulationResult& result) {
  const auto tr = [](const char* text) { return QCoreApplication::translate("MemoryErrorDialog", text); };
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Not simulated"),
                              tr("The scene needs more memory than a run may use."), QMessageBox::Ok, parent);
  box->setInformativeText(QString::fromStdString(result.error));
  box->setObjectName("memoryErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace posturelab::gui
