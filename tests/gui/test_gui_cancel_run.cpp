// SPDX-License-Identifier: GPL-3.0-or-later
// Long background work in the workbench shows progress and can be cancelled (issue 14), offscreen
// with real mouse and key events: a long simulation (2000 plant substeps per control step, so
// a run lasts minutes while its trace stays small) shows its progress bar and Cancel in the
// status bar; a click on Cancel, or Esc, stops it, the status bar says how far it got, and the
// result and trace on display are the ones from before. A slow obstacle map (a long arm) shows
// its own bar and stops the same way. QTRY_* waits are hang guards, not timing limits.
#include <QtTest>

#include <QApplication>
#include <QLabel>
#include <QProgressBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QToolButton>

#include <QUndoStack>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/document/scene_commands.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/runners/background_work_bar.hpp"
#include "posturelab/io/scene_json.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Turns a hang into a failure; not a timing limit [ms].
constexpr int kHangGuard = 60000;

/// The paper scene made slow to simulate but small to keep: 60 s at 1 ms with 2000 plant
/// substeps per control step (≈ 100 s of work here; cancelled long before).
Scene longScene() {
  Scene scene = Scene::paperDefaults();
  scene.timing.duration = 60.0;
  scene.simulation.dt = 0.001;
  scene.simulation.substeps = 2000;
  return scene;
}

/// The slow scene 0.05 s long: quick to run, and one edit (lengthen) away from the long one.
/// A cancelled run of an edit keeps the result on display; opening another scene would not.
Scene shortSlowScene() {
  Scene scene = longScene();
  scene.timing.duration = 0.05;
  return scene;
}

/// "Simulation cancelled at t = 1.234 s" → 1.234; −1 when the message is not that.
double cancelledAt(const QString& message) {
  static const QString prefix = "Simulation cancelled at t = ";
  if (!message.startsWith(prefix) || !message.endsWith(" s")) return -1.0;
  bool ok = false;
  const double t = message.mid(prefix.size(), message.size() - prefix.size() - 2).toDouble(&ok);
  return ok ? t : -1.0;
}

}  // namespace

class TestGuiCancelRun : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_cancel_run"));
    window_ = std::make_unique<MainWindow>();
    QVERIFY(testing::showUntilIdle(*window_, QSize(1400, 900), kHangGuard, testing::Activation::Activate));
  }
  void cleanupTestCase() { window_.reset(); }

  void cancelButtonStopsALongSimulation() { cancelLongSimulation(false); }
  void escapeStopsALongSimulation() { cancelLongSimulation(true); }

  void anEditAfterACancelRunsAgain() {
    window_->setScene(SceneFile(shortSlowScene()), QString());
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    const auto before = window_->result();
    QVERIFY(before != nullptr);
    lengthen();
    auto* group = window_->statusBar()->findChild<QWidget*>("simulationProgressGroup");
    QVERIFY(group != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(group->isVisible(), kHangGuard);
    QTest::keyClick(window_->workspaceView(), Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->simulationRunner()->isBusy(), kHangGuard);
    QVERIFY(window_->result() == before);
    // A short scene afterwards runs and is shown as usual.
    Scene shorter = Scene::paperDefaults();
    shorter.timing.duration = 3.0;
    window_->setScene(SceneFile(shorter), QString());
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    QVERIFY(window_->result() != before);
    QCOMPARE(window_->result()->scene.timing.duration, 3.0);
    QVERIFY(!group->isVisible());
  }

  void obstacleMapShowsProgressAndCancels() {
    window_->setScene(SceneFile(Scene::paperDefaults()), QString());
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    const int cancelledBefore = window_->obstacleMapRunner()->jobsCancelled();
    // A long arm: each of the map's 200 × 200 postures checks n links against the obstacles
    // and each other, so the full map takes seconds.
    Scene longArm = Scene::paperDefaults();
    LinkDefinition link;
    link.length = 0.8 / 600;
    link.mass = 0.3 / 60;
    longArm.arm.definition.links.assign(600, link);
    window_->setScene(SceneFile(longArm), QString());
    auto* group = window_->statusBar()->findChild<QWidget*>("obstacleMapProgressGroup");
    QVERIFY(group != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(group->isVisible(), kHangGuard);
    auto* label = group->findChild<QLabel*>("obstacleMapProgressLabel");
    QVERIFY(label != nullptr);
    QVERIFY2(label->text().startsWith("Obstacle map "), qPrintable(label->text()));
    auto* bar = group->findChild<QProgressBar*>("obstacleMapProgress");
    QVERIFY(bar != nullptr && bar->maximum() >= ObstacleMapRunner::kCoarseMinNodes);
    auto* cancel = group->findChild<QToolButton*>("obstacleMapCancelButton");
    QVERIFY(cancel != nullptr && cancel->isVisible());
    // Every message the status bar shows from here: another message (the long arm's simulation)
    // may replace the map's at once, so the map's is looked for among them.
    QSignalSpy messages(window_->statusBar(), &QStatusBar::messageChanged);
    const auto saidCancelled = [&messages] {
      for (const QList<QVariant>& shown : messages)
        if (shown.at(0).toString().startsWith("Obstacle map cancelled")) return true;
      return false;
    };
    QTest::mouseClick(cancel, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->obstacleMapRunner()->isBusy(), kHangGuard);
    QCOMPARE(window_->obstacleMapRunner()->jobsCancelled(), cancelledBefore + 1);
    QVERIFY(!group->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(saidCancelled(), kHangGuard);
    QVERIFY(window_->waitUntilIdle(kHangGuard));
  }

 private:
  /// Makes the scene on display 60 s long with one undoable edit: a long run of the same scene.
  void lengthen() {
    auto edit = SceneEditCommand::create(window_->document(), edit::SetDuration{60.0});
    QVERIFY(edit.ok());
    window_->document()->undoStack()->push(edit.value());
  }

  /// Starts the long scene, cancels it (Cancel button or Esc) and checks what is on display.
  void cancelLongSimulation(bool escape) {
    window_->setScene(SceneFile(shortSlowScene()), QString());
    QVERIFY(window_->waitUntilIdle(kHangGuard));
    const auto before = window_->result();
    QVERIFY(before != nullptr && !before->runs.empty());
    const Eigen::Index rowsBefore = before->runs.front().trace.rows();
    const int cancelledBefore = window_->simulationRunner()->jobsCancelled();
    auto* cancelAction = window_->backgroundWork()->cancelAction();
    QVERIFY(!cancelAction->isEnabled());  // nothing long runs: Esc keeps its other meanings

    lengthen();
    auto* group = window_->statusBar()->findChild<QWidget*>("simulationProgressGroup");
    QVERIFY(group != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(group->isVisible(), kHangGuard);
    auto* bar = group->findChild<QProgressBar*>("simulationProgress");
    QVERIFY(bar != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(bar->value() > 0, kHangGuard);
    QVERIFY(bar->value() < bar->maximum());
    QCOMPARE(bar->maximum(), 60000);  // the one controller's N = T/dt control steps
    QVERIFY(cancelAction->isEnabled());
    QVERIFY(window_->simulationRunner()->isBusy());

    if (escape) {
      QTest::keyClick(window_->workspaceView(), Qt::Key_Escape);
    } else {
      auto* cancel = group->findChild<QToolButton*>("simulationCancelButton");
      QVERIFY(cancel != nullptr && cancel->isVisible());
      QTest::mouseClick(cancel, Qt::LeftButton);
    }
    QTRY_VERIFY_WITH_TIMEOUT(!window_->simulationRunner()->isBusy(), kHangGuard);
    QCOMPARE(window_->simulationRunner()->jobsCancelled(), cancelledBefore + 1);
    const QString message = window_->statusBar()->currentMessage();
    const double t = cancelledAt(message);
    QVERIFY2(t >= 0.0 && t < 60.0, qPrintable(message));
    QVERIFY(!group->isVisible());
    QVERIFY(!cancelAction->isEnabled());
    // The result and trace from before stay on display; the cancelled run is not shown.
    QVERIFY(window_->result() == before);
    QVERIFY(window_->simulationRunner()->lastResult() == before);
    QCOMPARE(window_->result()->runs.front().trace.rows(), rowsBefore);
    QCOMPARE(window_->result()->scene.timing.duration, shortSlowScene().timing.duration);
  }

  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiCancelRun)
#include "test_gui_cancel_run.moc"
