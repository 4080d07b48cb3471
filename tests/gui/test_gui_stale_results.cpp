// SPDX-License-Identifier: GPL-3.0-or-later
// Nothing stale under a new file (issue 27 item 2), offscreen with real key events: a result
// is shown only for the scene it was computed from. Opening another file while the first
// file's run is on its way never shows that run (its result, its "cancelled" line) under the
// new title; opening a file empties at once what showed the old scene (its divergence banner,
// arm, plots and status labels), and it stays empty when the new file's run is cancelled with Esc;
// the same through Ctrl+O and the real open dialog.
// QTRY_* waits are hang guards, not timing limits.
#include <QtTest>

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QLineEdit>
#include <QLabel>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/runners/background_work_bar.hpp"
#include "posturelab/io/scene_json.hpp"
#include "widgets/torque_plot.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure; not a timing limit [ms].
constexpr int kHangGuard = 120000;

/// The paper scene, slow to simulate (many plant substeps per control step) but small to keep.
Scene slowScene(int substeps) {
  Scene scene = Scene::paperDefaults();
  scene.name = "slow";
  scene.timing.duration = 20.0;
  scene.simulation.dt = 0.001;
  scene.simulation.substeps = substeps;
  return scene;
}

/// The paper scene under PD gains that make it diverge at once (a banner on display).
Scene divergingScene(const std::string& name) {
  Scene scene = Scene::paperDefaults();
  scene.name = name;
  scene.controller.type = ControllerType::Pd;
  scene.controller.kp = 1e9;
  scene.controller.kv = 1e7;
  return scene;
}

/// A short scene with another link count, so what belongs to it is told apart at a glance.
Scene otherScene() {
  Scene scene = Scene::paperDefaults();
  scene.name = "other";
  scene.timing.duration = 2.0;
  LinkDefinition link = scene.arm.definition.links.front();
  scene.arm.definition.links.assign(4, link);
  return scene;
}

}  // namespace

class TestGuiStaleResults : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_stale_results"));
    QVERIFY(dir_.isValid());
    QVERIFY(saveSceneFile(otherScene(), path("other.plab.json").toStdString()).ok());
    window_ = std::make_unique<MainWindow>();
    QVERIFY(testing::showUntilIdle(*window_, QSize(1400, 900), kHangGuard, testing::Activation::Activate));
  }
  void cleanupTestCase() { window_.reset(); }

  void anOldRunNeverShowsUnderANewFile() {
    // The slow file's run is replaced by another of it (compare on) before the other file is
    // opened: that second run is the one that, superseding, would run to its end.
    QVERIFY(saveSceneFile(slowScene(40), path("slow.plab.json").toStdString()).ok());
    SimulationRunner* runner = window_->simulationRunner();
    const int started = runner->jobsStarted();
    QVERIFY(window_->openFile(path("slow.plab.json")));
    QTRY_COMPARE_WITH_TIMEOUT(runner->jobsStarted(), started + 1, kHangGuard);
    window_->compareAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(runner->jobsStarted(), started + 2, kHangGuard);
    QVERIFY(runner->isBusy());
    QStringList delivered;  // the scene of every result delivered from here on
    QObject context;
    connect(window_->simulationRunner(), &SimulationRunner::finished, &context,
            [&delivered](std::shared_ptr<const SimulationResult> result) {
              delivered << QString::fromStdString(result->scene.name);
            });
    QSignalSpy messages(window_->statusBar(), &QStatusBar::messageChanged);
    QVERIFY(window_->openFile(path("other.plab.json")));
    QVERIFY2(window_->windowTitle().contains("other"), qPrintable(window_->windowTitle()));
    QVERIFY(window_->result() == nullptr);
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    // Every result delivered since the other file was opened is of that file.
    QVERIFY(!delivered.isEmpty());
    for (const QString& name : delivered) QCOMPARE(name, QString("other"));
    for (const QList<QVariant>& shown : messages)
      QVERIFY2(!shown.at(0).toString().contains("cancelled"), qPrintable(shown.at(0).toString()));
    QVERIFY(window_->result() != nullptr);
    QCOMPARE(window_->result()->scene.links(), 4);
    QCOMPARE(window_->torquePlot()->jointCount(), 4);
    window_->compareAction()->trigger();
    QVERIFY(window_->waitUntilIdle(kHangGuard));
  }

  void escapeThenOpenLeavesNothingOfTheOldScene() {
    // A diverging run on display: its banner, its 10-link arm and plots.
    const Scene diverging = divergingScene("diverging");
    QVERIFY(saveSceneFile(diverging, path("diverging.plab.json").toStdString()).ok());
    QVERIFY(window_->openFile(path("diverging.plab.json")));
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    widgets::WorkspaceView* view = window_->workspaceView();
    QVERIFY2(!view->frame().bannerText.isEmpty(), "the diverging scene should show its banner");
    QCOMPARE(window_->torquePlot()->jointCount(), diverging.links());
    // A slow file opened: at once, before its run arrives, nothing of the diverging scene.
    QVERIFY(saveSceneFile(slowScene(2000), path("slow-for-escape.plab.json").toStdString()).ok());
    QVERIFY(window_->openFile(path("slow-for-escape.plab.json")));
    const auto nothingOfTheOldScene = [&] {
      QVERIFY(window_->result() == nullptr);
      QVERIFY(view->frame().bannerText.isEmpty());
      QVERIFY(view->frame().actualArm.isEmpty());
      QCOMPARE(window_->torquePlot()->jointCount(), 0);
      for (const char* name : {"statusTime", "statusPosture", "statusTip", "statusStability"}) {
        auto* label = window_->statusBar()->findChild<QLabel*>(name);
        QVERIFY(label != nullptr);
        QVERIFY2(label->text().isEmpty(), qPrintable(QString("%1: %2").arg(name, label->text())));
      }
    };
    nothingOfTheOldScene();
    if (QTest::currentTestFailed()) return;
    // Its run cancelled with Esc: still nothing of the diverging scene.
    auto* group = window_->statusBar()->findChild<QWidget*>("simulationProgressGroup");
    QVERIFY(group != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(group->isVisible(), kHangGuard);
    QTest::keyClick(view, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->simulationRunner()->isBusy(), kHangGuard);
    QVERIFY2(window_->statusBar()->currentMessage().startsWith("Simulation cancelled"),
             qPrintable(window_->statusBar()->currentMessage()));
    nothingOfTheOldScene();
    if (QTest::currentTestFailed()) return;
    // The next file: the cancellation's line goes too, and its own run is shown.
    QVERIFY(window_->openFile(path("other.plab.json")));
    QVERIFY(!window_->statusBar()->currentMessage().contains("cancelled"));
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    QCOMPARE(window_->result()->scene.links(), 4);
    QCOMPARE(view->frame().actualArm.size(), 5);
    QVERIFY(view->frame().bannerText.isEmpty());
  }

  void ctrlOThroughTheFileDialogClearsTheOldSceneAtOnce() {
    // The same as a user does it: Ctrl+O, the file's name in the open dialog's name field, Return.
    // The dialog runs its own modal loop (getOpenFileName), so it is answered from a timer
    // inside that loop; a modal still up after the hang guard is closed (a failure, not a hang).
    QVERIFY(saveSceneFile(divergingScene("diverging-again"), path("diverging-again.plab.json").toStdString()).ok());
    QVERIFY(window_->openFile(path("diverging-again.plab.json")));
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    widgets::WorkspaceView* view = window_->workspaceView();
    QVERIFY(!view->frame().bannerText.isEmpty());
    QVERIFY(saveSceneFile(slowScene(2000), path("slow-through-dialog.plab.json").toStdString()).ok());

    bool answered = false;
    int tries = 0;
    QTimer answer;
    answer.setInterval(20);
    connect(&answer, &QTimer::timeout, &answer, [&] {
      // whatever modal is still up after the hang guard (no dialog, or one the Return did not close)
      if (++tries * 20 > kHangGuard) {
        answer.stop();
        if (QWidget* modal = QApplication::activeModalWidget()) modal->close();
        return;
      }
      auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
      auto* edit = dialog != nullptr && !answered ? dialog->findChild<QLineEdit*>("fileNameEdit") : nullptr;
      if (edit == nullptr) return;
      answered = true;
      // set, not typed: typing opens the name completer's popup, which takes the Return
      edit->setText(path("slow-through-dialog.plab.json"));
      QTest::keyClick(edit, Qt::Key_Return);
    });
    answer.start();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_O, Qt::ControlModifier);  // returns when the dialog has closed
    answer.stop();
    QVERIFY2(answered, "Ctrl+O showed no file dialog");
    QVERIFY2(window_->windowTitle().contains("slow-through-dialog"), qPrintable(window_->windowTitle()));
    // At once, before the new file's run arrives: nothing of the diverging scene.
    QVERIFY(window_->result() == nullptr);
    QVERIFY(view->frame().bannerText.isEmpty());
    QVERIFY(view->frame().actualArm.isEmpty());
    QCOMPARE(window_->torquePlot()->jointCount(), 0);
    QVERIFY(!window_->statusBar()->currentMessage().contains("diverged"));
    window_->simulationRunner()->cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->simulationRunner()->isBusy(), kHangGuard);
  }

 private:
  QString path(const QString& name) const { return QDir(dir_.path()).filePath(name); }

  testing::IsolatedSettings settings_;
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiStaleResults)
#include "test_gui_stale_results.moc"
