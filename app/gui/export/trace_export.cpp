// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/trace_export.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QSaveFile>

#include <memory>
#include <string>

#include "engine/io/trace_csv.hpp"
#include "widgets/atomic_save.hpp"

namespace posturelab::gui {

namespace {

Failure writeFailure(const QString& path, const QString& reason) {
  return fail(QCoreApplication::translate("posturelab::gui::TraceExport", "cannot write %1: %2")
                  .arg(path, reason)
                  .toStdString());
}

/// Opens `file` and writes all of `text`; the failure names the file.
Result<std::monostate> writeAll(QSaveFile& file, const std::string& text) {
  if (!file.open(QIODevice::WriteOnly)) return writeFailure(file.fileName(), file.errorString());
  const auto size = static_cast<qint64>(text.size());
  if (file.write(text.data(), size) != size || file.error() != QFileDevice::NoError) {
    const QString reason = file.errorString();
    file.cancelWriting();
    return writeFailure(file.fileName(), reason);
  }
  return std::monostate{};
}

}  // namespace

QString traceFileName(ControllerType controller) {
  const std::string_view name = toString(controller);
  return QStringLiteral("trace-%1.csv").arg(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
}

Result<std::monostate> exportTraceCsv(const QString& path, const Trace& trace) {
  QSaveFile file(path);
  if (auto written = writeAll(file, traceToCsv(trace)); !written) return written;
  return widgets::commitSaveFile(file);
}

Result<std::vector<QString>> exportTraceCsvs(const QString& folder, const std::vector<SimulationRun>& runs) {
  if (!QDir().mkpath(folder))
    return fail(QCoreApplication::translate("posturelab::gui::TraceExport", "cannot create folder %1")
                    .arg(folder)
                    .toStdString());
  std::vector<std::unique_ptr<QSaveFile>> files;
  std::vector<QString> paths;
  for (const SimulationRun& run : runs) {
    paths.push_back(QDir(folder).filePath(traceFileName(run.controller)));
    files.push_back(std::make_unique<QSaveFile>(paths.back()));
    if (auto written = writeAll(*files.back(), traceToCsv(run.trace)); !written) return fail(written.error());
  }
  for (auto& file : files)
    if (auto committed = widgets::commitSaveFile(*file); !committed) return fail(committed.error());
  return paths;
}

}  // namespace posturelab::gui
