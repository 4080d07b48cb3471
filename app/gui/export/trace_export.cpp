// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/trace_export.hpp"

#include <QCoreApplication>
#include <QDir>

#include <string>

#include "posturelab/core/output_lock.hpp"
#include "posturelab/io/trace_csv.hpp"
#include "widgets/atomic_save.hpp"

namespace posturelab::gui {

QString traceFileName(ControllerType controller) {
  const std::string_view name = toString(controller);
  return QStringLiteral("trace-%1.csv").arg(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
}

Result<std::monostate> exportTraceCsv(const QString& path, const Trace& trace) {
  return widgets::saveBytesAtomically(path, QByteArray::fromStdString(traceToCsv(trace)));
}

Result<std::vector<QString>> exportTraceCsvs(const QString& folder, const std::vector<SimulationRun>& runs) {
  if (!QDir().mkpath(folder))
    return fail(QCoreApplication::translate("posturelab::gui::TraceExport", "cannot create folder %1")
                    .arg(folder)
                    .toStdString());
  // The folder's run set (trace-<controller>.csv) has one writer at a time, as
  // `posturelab-cli run --out` (engine/core/output_lock.hpp).
  const auto lock = OutputLock::acquire(folder.toStdString(), "run", "posturelab, trace export");
  if (!lock) return lock.failure();
  // every file staged first, then all moved into place
  StagedFiles files;
  std::vector<QString> paths;
  for (const SimulationRun& run : runs) {
    paths.push_back(QDir(folder).filePath(traceFileName(run.controller)));
    if (auto staged = widgets::stageBytes(files, paths.back(), QByteArray::fromStdString(traceToCsv(run.trace)));
        !staged)
      return staged.failure();
  }
  if (auto committed = files.commit(); !committed) return committed.failure();
  return paths;
}

}  // namespace posturelab::gui
