// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/plot_exporter.hpp"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QStatusBar>

#include <chrono>
#include <future>
#include <vector>

#include "app/gui/export/export_folders.hpp"
#include "app/gui/main_window.hpp"
#include "widgets/error_plot.hpp"
#include "widgets/motor_marks.hpp"
#include "widgets/run_figures.hpp"
#include "widgets/torque_plot.hpp"

namespace posturelab::gui {
namespace {

constexpr int kMessageMilliseconds = 8000;
/// Exports shorter than this show no progress dialog [ms].
constexpr int kProgressDelayMilliseconds = 300;

/// A file-name stem from a scene name: letters, digits, '-' and '_' kept, the rest '-'.
QString stemFor(const QString& sceneName) {
  QString stem;
  for (QChar c : sceneName.trimmed().toLower())
    stem += (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_')) ? c : QLatin1Char('-');
  while (stem.contains(QStringLiteral("--"))) stem.replace(QStringLiteral("--"), QStringLiteral("-"));
  stem = stem.section(QLatin1Char('-'), 0, -1, QString::SectionSkipEmpty);
  return stem.isEmpty() ? QStringLiteral("posturelab") : stem;
}

/// Runs `work` on a worker thread while the GUI thread keeps turning its event loop (the
/// progress dialog paints, Cancel is read): `keepWaiting()` is called every few milliseconds
/// and returns false once the user cancelled. A cancelled wait still lets the work end (it
/// writes its file atomically: whole or not at all), so nothing is left half-written.
/// Returns the work's result and whether the user cancelled meanwhile.
template <typename Work>
auto offGuiThread(Work work, const std::function<bool()>& keepWaiting, bool& cancelled) {
  auto future = std::async(std::launch::async, std::move(work));
  while (future.wait_for(std::chrono::milliseconds(10)) != std::future_status::ready)
    if (keepWaiting && !keepWaiting()) cancelled = true;
  return future.get();
}

}  // namespace

PlotExporter::PlotExporter(MainWindow* window)
    : QObject(window), window_(window), action_(new QAction(tr("&Plots…"), this)) {
  action_->setObjectName("exportPlotsAction");
  action_->setStatusTip(tr("Write the torque and error plots to PNG, PDF or SVG"));
  action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  action_->setEnabled(false);
  connect(action_, &QAction::triggered, this, &PlotExporter::openDialog);
  // The window shows a valid result (it keeps the previous one when a run cannot start); this
  // may run before the window takes the new result, so the result itself is looked at too.
  connect(window_->simulationRunner(), &SimulationRunner::finished, this,
          [this](const std::shared_ptr<const SimulationResult>& result) {
            const bool valid = result && result->error.empty() && !result->runs.empty();
            action_->setEnabled(valid || window_->result() != nullptr);
          });
}

void PlotExporter::openDialog() {
  if (dialog_ || !window_->result()) return;
  PlotExportChoice initial = last_;
  const QString file = window_->document()->filePath();
  initial.folder = exportFolder(ExportKind::Plots, file);
  initial.stem = file.isEmpty()
                     ? stemFor(QString::fromStdString(window_->result()->scene.name))
                     : QFileInfo(file).fileName().section(QLatin1Char('.'), 0, 0);
  dialog_ = new PlotExportDialog(initial, window_);
  dialog_->setAttribute(Qt::WA_DeleteOnClose);
  // The export runs after the dialog has finished closing: its progress dialog processes
  // events, and the accepted dialog (delete-on-close) must not be deleted under its own signal.
  connect(dialog_, &QDialog::accepted, this, [this] {
    const PlotExportChoice choice = dialog_->choice();
    QMetaObject::invokeMethod(this, [this, choice] { finish(choice); }, Qt::QueuedConnection);
  });
  connect(dialog_, &QObject::destroyed, this, [this] { dialog_ = nullptr; });
  dialog_->open();
}

void PlotExporter::finish(const PlotExportChoice& choice) {
  last_ = choice;
  QProgressDialog progress(tr("Exporting plots…"), tr("Cancel"), 0, 1, window_);
  progress.setObjectName("plotExportProgress");
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(kProgressDelayMilliseconds);
  Result<QStringList> written = exportPlots(choice, [&progress](int done, int total) {
    progress.setMaximum(total);
    progress.setValue(done);
    QCoreApplication::processEvents();
    return !progress.wasCanceled();
  });
  progress.reset();
  if (written) {
    rememberExportFolder(ExportKind::Plots, choice.folder);
    const QString message = tr("Exported %n plot file(s) to %1", nullptr,
                               static_cast<int>(written->size()))
                                .arg(QDir::toNativeSeparators(choice.folder));
    window_->statusBar()->showMessage(message, kMessageMilliseconds);
    emit exported(true, message);
    return;
  }
  const QString message = tr("Plot export failed: %1").arg(QString::fromStdString(written.error()));
  window_->statusBar()->showMessage(message, kMessageMilliseconds);
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Export failed"), message, QMessageBox::Ok,
                              window_);
  box->setObjectName("plotExportErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  emit exported(false, message);
}

Result<QStringList> PlotExporter::exportPlots(const PlotExportChoice& choice,
                                              const Progress& progress) {
  const auto result = window_->result();
  if (!result || result->runs.empty()) return fail("there is no simulated run to plot");
  if (!QFileInfo(choice.folder).isDir())
    return fail("'" + QDir::toNativeSeparators(choice.folder).toStdString() + "' is not a folder");
  std::vector<widgets::PlotFormat> formats;
  if (choice.png) formats.push_back(widgets::PlotFormat::Png);
  if (choice.pdf) formats.push_back(widgets::PlotFormat::Pdf);
  if (choice.svg) formats.push_back(widgets::PlotFormat::Svg);

  const SimulationRun& own = result->runs.front();
  std::vector<const SimulationRun*> runs;
  for (const SimulationRun& run : result->runs) runs.push_back(&run);
  widgets::FigureOptions figure;
  figure.page = choice.page;
  figure.joint = window_->torquePlot()->selectedJoint();
  figure.logScale = window_->errorPlot()->logScale();
  figure.limits = widgets::torqueLimitLines(result->scene);
  const QString sceneName = QString::fromStdString(result->scene.name);
  const QDir folder(choice.folder);

  QStringList written;
  const int total = static_cast<int>(formats.size()) * ((choice.torques ? 1 : 0) + (choice.errors ? 1 : 0));
  auto goOn = [&]() -> Result<std::monostate> {
    if (progress && !progress(static_cast<int>(written.size()), total))
      return fail("cancelled after " + std::to_string(written.size()) + " of " +
                  std::to_string(total) + " files");
    return std::monostate{};
  };
  // Laying out and drawing a figure needs the widget (GUI thread, short); rasterising a PNG,
  // encoding it and the durable write do not (seconds at 300 dpi): those run on a worker while
  // the event loop turns.
  auto write = [&](const QString& name, const Result<widgets::PreparedPlot>& prepared) -> Result<std::monostate> {
    const QString path = folder.filePath(name);
    if (!prepared) return fail(QDir::toNativeSeparators(path).toStdString() + ": " + prepared.error());
    bool cancelled = false;
    const auto keepWaiting = [&] { return !progress || progress(static_cast<int>(written.size()), total); };
    Result<std::monostate> saved = offGuiThread(
        [&path, &prepared]() -> Result<std::monostate> {
          const Result<QByteArray> bytes = widgets::finishPlot(*prepared);
          if (!bytes) return fail(QDir::toNativeSeparators(path).toStdString() + ": " + bytes.error());
          return widgets::saveBytesAtomically(path, *bytes);
        },
        keepWaiting, cancelled);
    if (saved) written << path;
    if (saved && cancelled)
      return fail("cancelled after " + std::to_string(written.size()) + " of " + std::to_string(total) + " files");
    return saved;
  };
  for (widgets::PlotFormat format : formats) {
    const QString suffix = widgets::toSuffix(format);
    if (choice.torques) {
      if (auto ok = goOn(); !ok) return ok.failure();
      // "as shown" is the dock's one run; the whole-run figure is the same run, redrawn
      figure.page.title = tr("%1 — joint torques, %2")
                              .arg(sceneName, QString::fromUtf8(toString(own.controller).data()));
      const QString name = QStringLiteral("%1-torques-%2.%3")
                               .arg(choice.stem, QString::fromUtf8(toString(own.controller).data()), suffix);
      const Result<widgets::PreparedPlot> prepared =
          choice.wholeRun ? widgets::prepareTorqueFigure(own, format, figure)
                          : widgets::preparePlot(*window_->torquePlot()->plot(), format, figure.page);
      if (auto ok = write(name, prepared); !ok) return ok.failure();
    }
    if (choice.errors) {
      if (auto ok = goOn(); !ok) return ok.failure();
      figure.page.title = tr("%1 — tracking errors").arg(sceneName);
      const QString name = QStringLiteral("%1-errors.%2").arg(choice.stem, suffix);
      const Result<widgets::PreparedPlot> prepared =
          choice.wholeRun ? widgets::prepareErrorFigure(runs, format, figure)
                          : widgets::preparePlot(*window_->errorPlot()->plot(), format, figure.page);
      if (auto ok = write(name, prepared); !ok) return ok.failure();
    }
  }
  if (progress) progress(total, total);
  return written;
}

}  // namespace posturelab::gui
