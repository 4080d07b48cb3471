// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/export/background_export.hpp"

#include <QThread>
#include <QWidget>

#include "app/gui/runners/job_progress_dialog.hpp"

namespace posturelab::gui {

BackgroundExport::BackgroundExport(QWidget* dialogParent) : QObject(dialogParent), dialogParent_(dialogParent) {}

BackgroundExport::~BackgroundExport() {
  if (thread_ != nullptr) {
    cancel_ = true;
    thread_->wait();
  }
}

bool BackgroundExport::start(const QString& title, Work work) {
  if (thread_ != nullptr) return false;
  cancel_ = false;
  dialog_ = std::make_unique<JobProgressDialog>(dialogParent_, title, tr("Writing…"), Qt::WindowModal);
  connect(dialog_.get(), &JobProgressDialog::cancelRequested, this, [this] { cancel_ = true; });
  thread_ = QThread::create([this, work = std::move(work)] {
    outcome_ = work(
        [this](int done, int total) {
          QMetaObject::invokeMethod(this, [this, done, total] { if (dialog_) dialog_->setProgress(done, total); },
                                    Qt::QueuedConnection);
        },
        &cancel_);
  });
  connect(thread_, &QThread::finished, this, [this] {
    thread_->wait();
    thread_->deleteLater();
    thread_ = nullptr;
    if (dialog_) dialog_->finish();
    dialog_.reset();
    const bool cancelled = !outcome_ && outcome_.failure().kind == FailureKind::Cancelled;
    emit finished(outcome_.ok(), cancelled, outcome_ ? QString() : QString::fromStdString(outcome_.error()));
  });
  thread_->start();
  return true;
}

}  // namespace posturelab::gui
