// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One file export at a time on a worker thread (File ▸ Export ▸ Video…, Interactive
/// replay…), with the workbench's job progress dialog (app/gui/runners/job_progress_dialog.hpp)
/// and its Cancel. The work reports progress and reads the cancel flag; it writes atomically,
/// so a cancelled or failed export leaves nothing.

#include <atomic>
#include <functional>
#include <memory>
#include <variant>

#include <QObject>
#include <QString>

#include "posturelab/core/result.hpp"

class QThread;
class QWidget;

namespace posturelab::gui {

class JobProgressDialog;

class BackgroundExport : public QObject {
  Q_OBJECT
 public:
  /// The work: calls progress(done, total) (any thread), stops when *cancel reads true.
  using Work = std::function<Result<std::monostate>(const std::function<void(int, int)>& progress,
                                                    const std::atomic<bool>* cancel)>;

  explicit BackgroundExport(QWidget* dialogParent);
  /// Cancels a running export and waits for it.
  ~BackgroundExport() override;

  /// Starts `work` with a progress dialog titled `title`; false when one is running.
  bool start(const QString& title, Work work);
  bool isRunning() const { return thread_ != nullptr; }
  void cancel() { cancel_ = true; }

 signals:
  /// The export ended (GUI thread): ok, or cancelled, or failed with `error`.
  void finished(bool ok, bool cancelled, const QString& error);

 private:
  QWidget* dialogParent_;
  QThread* thread_ = nullptr;
  std::atomic<bool> cancel_{false};
  std::unique_ptr<JobProgressDialog> dialog_;
  Result<std::monostate> outcome_ = std::monostate{};
};

}  // namespace posturelab::gui
