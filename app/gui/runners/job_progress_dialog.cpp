// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/runners/job_progress_dialog.hpp"

#include <algorithm>

#include <QProgressDialog>

namespace posturelab::gui {

JobProgressDialog::JobProgressDialog(QWidget* parent, const QString& title, const QString& label,
                                     Qt::WindowModality modality)
    : QObject(parent) {
  dialog_ = new QProgressDialog(label, tr("Cancel"), 0, 100, parent);
  dialog_->setWindowTitle(title);
  dialog_->setWindowModality(modality);
  dialog_->setMinimumDuration(kShowAfterMilliseconds);
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  dialog_->setValue(0);
  // QProgressDialog says canceled() also when it is closed or reset: only the user's counts.
  connect(dialog_, &QProgressDialog::canceled, this, [this] {
    if (!finishing_) emit cancelRequested();
  });
}

JobProgressDialog::~JobProgressDialog() { finish(); }

void JobProgressDialog::setProgress(int done, int total) {
  if (!dialog_ || finishing_) return;
  dialog_->setMaximum(std::max(total, 1));
  dialog_->setValue(std::clamp(done, 0, std::max(total, 1)));
}

void JobProgressDialog::restart() {
  if (!dialog_ || finishing_) return;
  dialog_->setValue(0);
}

void JobProgressDialog::finish() {
  if (!dialog_) return;
  finishing_ = true;
  // Closed now, so that a window-modal dialog gives the input back at once.
  dialog_->close();
  dialog_->deleteLater();
  dialog_ = nullptr;
}

bool JobProgressDialog::isVisible() const { return dialog_ && dialog_->isVisible(); }

}  // namespace posturelab::gui
