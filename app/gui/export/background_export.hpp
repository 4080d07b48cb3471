// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One file export at a time off the GUI thread (File ▸ Export ▸ Video…, Interactive
/// replay…), on a DebouncedJob like every background job of the workbench, with the job
/// progress dialog (app/gui/runners/job_progress_dialog.hpp) and its Cancel. The work reports
/// progress and reads the cancel flag through its RunControl; it writes atomically, so a
/// cancelled or failed export leaves nothing.

#include <functional>
#include <memory>
#include <variant>

#include <QObject>
#include <QString>

#include "app/gui/runners/debounced_job.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/core/run_control.hpp"

class QWidget;

namespace posturelab::gui {

class JobProgressDialog;

class BackgroundExport : public QObject {
  Q_OBJECT
 public:
  /// The work, on the worker thread: reports (done, total) and stops when cancelled, both
  /// through `control`.
  using Work = std::function<Result<std::monostate>(const RunControl& control)>;

  explicit BackgroundExport(QWidget* dialogParent);
  /// Cancels a running export and waits for it (DebouncedJob's destructor).
  ~BackgroundExport() override;

  /// Starts `work` with a progress dialog titled `title`; false when one is running.
  bool start(const QString& title, Work work);
  bool isRunning() const { return job_.isBusy(); }
  /// Stops the export (its file is not written); finished() says cancelled.
  void cancel();

 signals:
  /// The export ended (GUI thread): ok, or cancelled, or failed with `error`.
  void finished(bool ok, bool cancelled, const QString& error);

 private:
  /// Closes the dialog and emits finished().
  void end(const Result<std::monostate>& outcome);

  QWidget* dialogParent_;
  DebouncedJob job_;
  std::unique_ptr<JobProgressDialog> dialog_;
};

}  // namespace posturelab::gui
