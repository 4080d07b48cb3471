// SPDX-License-Identifier: GPL-3.0-or-later
// File ▸ Export ▸ Video… and Interactive replay… (issue 25) driven through the menu's actions
// and their dialogs, on the paper scene: the files are written off the GUI thread (the window
// keeps answering), a video is an MP4 FFmpeg's demuxer opens with the frames asked for, the
// replay is the self-contained page, and Cancel in the progress dialog leaves nothing.
#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenu>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

#include "app/gui/export/background_export.hpp"
#include "app/gui/export/export_dialogs.hpp"
#include "app/gui/export/view_export_controller.hpp"
#include "app/gui/main_window.hpp"
#include "support/file_bytes.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/top_level_widgets.hpp"
#include "support/video_probe.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// How long to wait for a simulation or an export before failing [ms] (a hang guard).
constexpr int kWait = 120000;

}  // namespace

class TestGuiExportShare : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_export_share"));
    QVERIFY(files_.isValid());
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), QSize(1200, 800), kWait);
    QVERIFY(window_ != nullptr);
    QVERIFY(controller() != nullptr);
  }
  void cleanupTestCase() { window_.reset(); }

  void menuHasBothActions() {
    QMenu* menu = window_->exportMenu();
    QVERIFY(menu->actions().contains(controller()->videoAction()));
    QVERIFY(menu->actions().contains(controller()->replayAction()));
    QCOMPARE(controller()->videoAction()->text(), tr("&Video…"));
  }

  void videoThroughTheDialog() {
    const QString path = files_.filePath("menu.mp4");
    QMetaObject::invokeMethod(controller()->videoAction(), &QAction::trigger, Qt::QueuedConnection);
    auto* dialog = testing::waitForTopLevel<VideoExportDialog>("videoExportDialog", kWait);
    QVERIFY(dialog != nullptr);
    QCOMPARE(dialog->findChild<QSpinBox*>("widthSpin")->value(), 1280);  // the defaults
    QCOMPARE(dialog->findChild<QSpinBox*>("heightSpin")->value(), 720);
    QCOMPARE(dialog->findChild<QDoubleSpinBox*>("fpsSpin")->value(), 30.0);
    dialog->findChild<QSpinBox*>("widthSpin")->setValue(320);
    dialog->findChild<QSpinBox*>("heightSpin")->setValue(240);
    dialog->findChild<QDoubleSpinBox*>("fpsSpin")->setValue(5.0);
    dialog->findChild<QDoubleSpinBox*>("speedSpin")->setValue(2.0);
    auto* edit = dialog->findChild<QLineEdit*>("pathEdit");
    edit->clear();
    QTest::keyClicks(edit, path);
    QSignalSpy finished(controller()->backgroundExport(), &BackgroundExport::finished);
    dialog->findChild<QDialogButtonBox*>("buttonBox")->button(QDialogButtonBox::Ok)->click();
    QVERIFY(controller()->backgroundExport()->isRunning());  // the click returned: off the GUI thread
    QVERIFY(finished.wait(kWait));
    QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(2).toString()));
    QCOMPARE(testing::probeVideo(path).frames, 21);  // 8 s at 2× and 5 fps: ⌊4·5⌋ + 1
    QVERIFY(window_->statusBar()->currentMessage().contains("Saved the video"));
  }

  void cancelLeavesNothing() {
    QTemporaryDir folder;
    const QString path = folder.filePath("cancelled.mp4");
    RunVideoOptions options;
    options.size = QSize(640, 360);
    options.speed = 0.05;  // 4801 frames: long enough to press Cancel
    QSignalSpy finished(controller()->backgroundExport(), &BackgroundExport::finished);
    QVERIFY(controller()->exportVideo(path, options));
    // the job progress dialog shows once the job has lasted JobProgressDialog::kShowAfterMilliseconds
    QProgressDialog* shown = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((shown = [] {
                                for (QWidget* w : QApplication::topLevelWidgets())
                                  if (auto* p = qobject_cast<QProgressDialog*>(w); p && p->isVisible()) return p;
                                return static_cast<QProgressDialog*>(nullptr);
                              }()) != nullptr,
                             kWait);
    QPushButton* cancel = shown->findChild<QPushButton*>();
    QVERIFY(cancel != nullptr);
    QTest::mouseClick(cancel, Qt::LeftButton);
    QVERIFY(finished.count() > 0 || finished.wait(kWait));
    QCOMPARE(finished.first().at(1).toBool(), true);  // cancelled
    QVERIFY2(QDir(folder.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty(),
             qPrintable(QDir(folder.path()).entryList(QDir::Files | QDir::Hidden).join(", ")));
  }

  void replayThroughTheDialog() {
    const QString path = files_.filePath("menu.html");
    QMetaObject::invokeMethod(controller()->replayAction(), &QAction::trigger, Qt::QueuedConnection);
    auto* dialog = testing::waitForTopLevel<ReplayExportDialog>("replayExportDialog", kWait);
    QVERIFY(dialog != nullptr);
    dialog->findChild<QLineEdit*>("pathEdit")->setText(path);
    QSignalSpy finished(controller()->backgroundExport(), &BackgroundExport::finished);
    dialog->findChild<QDialogButtonBox*>("buttonBox")->button(QDialogButtonBox::Ok)->click();
    QVERIFY(finished.count() > 0 || finished.wait(kWait));
    QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(2).toString()));
    const QByteArray html = testing::readBytes(path);
    QVERIFY(html.startsWith("<!DOCTYPE html>"));
    QVERIFY(html.contains("\"format\":\"posturelab-replay\""));
    QVERIFY(html.contains("<output id=\"readout\""));
  }

 private:
  ViewExportController* controller() const { return window_->findChild<ViewExportController*>("viewExportController"); }
  testing::IsolatedSettings settings_;
  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiExportShare)
#include "test_gui_export_share.moc"
