// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The one progress dialog of the workbench's one-shot background jobs (plan path, draw tip
/// path): shown only when the job lasts (kShowAfterMilliseconds), with a Cancel button. Only
/// the user's Cancel (the button, Esc) asks the job to stop: closing the dialog when the job
/// ends (finish()) never does, so a job that failed on its own is reported as failed, with its
/// warning, not as cancelled.

#include <QObject>
#include <QPointer>
#include <QString>

class QProgressDialog;
class QWidget;

namespace posturelab::gui {

class JobProgressDialog : public QObject {
  Q_OBJECT
 public:
  /// Jobs shorter than this show no dialog [ms].
  static constexpr int kShowAfterMilliseconds = 300;

  /// A dialog over `parent` titled `title` saying `label`; `modality` Qt::WindowModal blocks
  /// the window while the job runs, Qt::NonModal lets the user go on working.
  JobProgressDialog(QWidget* parent, const QString& title, const QString& label, Qt::WindowModality modality);
  /// Closes the dialog (as finish()).
  ~JobProgressDialog() override;

  /// Progress: `done` of `total`.
  void setProgress(int done, int total);
  /// Back to 0 % for a job that starts over (the dialog stays if it is shown).
  void restart();
  /// The job ended (whatever its outcome): closes the dialog without cancelRequested.
  void finish();
  /// Whether the dialog is on screen.
  bool isVisible() const;

 signals:
  /// The user pressed Cancel (or Esc) in the dialog.
  void cancelRequested();

 private:
  QPointer<QProgressDialog> dialog_;
  bool finishing_ = false;
};

}  // namespace posturelab::gui
