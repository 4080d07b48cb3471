// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/background_export.hpp"

#include <QWidget>

#include "app/gui/runners/job_progress_dialog.hpp"

namespace posturelab::gui {

BackgroundExport::BackgroundExport(QWidget* dialogParent)
    : QObject(dialogParent), dialogParent_(dialogParent), job_(0) {}

BackgroundExport::~BackgroundExport() = default;

bool BackgroundExport::start(const QString& title, Work work) {
  if (job_.isBusy()) return false;
  dialog_ = std::make_unique<JobProgressDialog>(dialogParent_, title, tr("Writing…"), Qt::WindowModal);
  connect(dialog_.get(), &JobProgressDialog::cancelRequested, this, &BackgroundExport::cancel);
  connect(&job_, &DebouncedJob::progress, dialog_.get(), &JobProgressDialog::setProgress);
  job_.request([this, work = std::move(work)](const JobContext& context) -> std::function<void()> {
    auto outcome = std::make_shared<const Result<std::monostate>>(work(context.control));
    return [this, outcome] { end(*outcome); };
  });
  return true;
}

void BackgroundExport::cancel() {
  // A job not started yet is dropped without a delivery: report it here. A running one ends
  // with a Cancelled failure, which end() reports.
  if (job_.cancel() == DebouncedJob::Cancelled::Request) end(fail(FailureKind::Cancelled, "cancelled"));
}

void BackgroundExport::end(const Result<std::monostate>& outcome) {
  if (dialog_) dialog_->finish();
  dialog_.reset();
  const bool cancelled = !outcome && outcome.failure().kind == FailureKind::Cancelled;
  emit finished(outcome.ok(), cancelled, outcome ? QString() : QString::fromStdString(outcome.error()));
}

}  // namespace posturelab::gui
