// SPDX-License-Identifier: GPL-3.0-or-later
// The one progress dialog of the workbench's one-shot jobs (issue 23 point 4), offscreen with
// real mouse and key events: its Cancel button and Esc ask the job to stop; closing it when
// the job ends does not (the bug it replaces: a failed plan ended as "cancelled" and its
// warning was never shown). QTRY_* waits are hang guards, not timing limits.
#include <QtTest>

#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>

#include "app/gui/runners/job_progress_dialog.hpp"

using posturelab::gui::JobProgressDialog;

namespace {

/// Turns a hang into a failure; not a timing limit [ms].
constexpr int kHangGuard = 20000;

QProgressDialog* shownDialog(QWidget* parent) {
  for (QProgressDialog* dialog : parent->findChildren<QProgressDialog*>())
    if (dialog->isVisible()) return dialog;
  return nullptr;
}

}  // namespace

class TestGuiJobProgressDialog : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    window_ = std::make_unique<QWidget>();
    window_->resize(400, 300);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void cancelButtonAsksToStop() {
    JobProgressDialog progress(window_.get(), "Job", "Working…", Qt::WindowModal);
    QSignalSpy cancelled(&progress, &JobProgressDialog::cancelRequested);
    progress.setProgress(3, 10);
    QProgressDialog* dialog = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((dialog = shownDialog(window_.get())) != nullptr, kHangGuard);
    QCOMPARE(dialog->value(), 3);
    auto* button = dialog->findChild<QPushButton*>();
    QVERIFY(button != nullptr);
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(cancelled.count(), 1);
  }

  void escapeAsksToStop() {
    JobProgressDialog progress(window_.get(), "Job", "Working…", Qt::NonModal);
    QSignalSpy cancelled(&progress, &JobProgressDialog::cancelRequested);
    QProgressDialog* dialog = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((dialog = shownDialog(window_.get())) != nullptr, kHangGuard);
    QTest::keyClick(dialog, Qt::Key_Escape);
    QCOMPARE(cancelled.count(), 1);
  }

  void finishingIsNoCancel() {
    JobProgressDialog progress(window_.get(), "Job", "Working…", Qt::WindowModal);
    QSignalSpy cancelled(&progress, &JobProgressDialog::cancelRequested);
    QTRY_VERIFY_WITH_TIMEOUT(shownDialog(window_.get()) != nullptr, kHangGuard);
    progress.finish();
    QVERIFY(!progress.isVisible());
    QVERIFY(shownDialog(window_.get()) == nullptr);
    QCOMPARE(cancelled.count(), 0);
    // Input reaches the window again at once: a window-modal dialog is gone.
    QVERIFY(QApplication::activeModalWidget() == nullptr);
  }

 private:
  std::unique_ptr<QWidget> window_;
};

QTEST_MAIN(TestGuiJobProgressDialog)
#include "test_gui_job_progress_dialog.moc"
