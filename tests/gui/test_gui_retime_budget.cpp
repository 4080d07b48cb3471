// SPDX-License-Identifier: GPL-3.0-or-later
// The time-optimal timing the workbench computes on its GUI thread at every edit stays small
// (app/gui/document/workbench_retime.hpp). The monkey's seed 23 froze the window for 2 s of
// GUI-thread CPU with "spin NumberSpinBox Up × 6" on a time-optimal arm of many links: each
// step retimed the path, (2n + 1)²·N pairs of bounds, on the GUI thread. Here, with real key
// presses: Up on Properties ▸ Arm ▸ Links n of a time-optimal scene steps up to
// workbenchRetimeLinks() and is refused beyond with the reason in the status bar, the scene
// left as it was; Simulation ▸ Fastest timing on an arm above it is refused the same way; and a
// time-optimal file above it is refused when opened, before it is retimed (it took up to 5 s).

#include <QAction>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/gui/document/workbench_retime.hpp"
#include "app/gui/main_window.hpp"
#include "posturelab/control/time_optimal_scaling.hpp"
#include "widgets/properties_panel.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/properties_fields.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Hang guard for a run [ms]; not a timing limit.
constexpr int kIdleWait = 60000;

QSpinBox* linksField(MainWindow& window) {
  return qobject_cast<QSpinBox*>(window.propertiesPanel()->editorFor(QStringLiteral("/arm/links")));
}

QAction* fastestTiming(MainWindow& window) {
  for (QAction* action : window.findChildren<QAction*>())
    if (action->text() == QStringLiteral("&Fastest timing")) return action;
  return nullptr;
}

}  // namespace

class TestGuiRetimeBudget : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_retime_budget"));
    QLocale::setDefault(QLocale::c());
    QCOMPARE(workbenchRetimeLinks(), 49);
  }
  void cleanup() { window_.reset(); }

  void linksOfATimeOptimalSceneStepUpToTheBudget() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), QSize(1400, 900),
                                    kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    QVERIFY(window_->document()->scene().timing.profile == TimingProfile::TimeOptimal);
    QSpinBox* links = linksField(*window_);
    QVERIFY(links != nullptr);
    const int most = workbenchRetimeLinks();
    testing::typeInto(links, QString::number(most - 3));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(window_->document()->scene().links(), most - 3);
    // Seed 23's event: Up × 6 on the field. Three steps are taken, the next three refused.
    links->setFocus(Qt::TabFocusReason);
    for (int k = 0; k < 6; ++k) QTest::keyClick(links, Qt::Key_Up);
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(window_->document()->scene().links(), most);
    QCOMPARE(links->value(), most);
    const QString message = window_->statusBar()->currentMessage();
    QVERIFY2(message.contains(QStringLiteral("at most %1 links").arg(most)) &&
                 message.contains(QStringLiteral("would have %1").arg(most + 1)),
             qPrintable(message));
    // The refusals left the scene time-optimal, its timing that of `most` links.
    QVERIFY(window_->document()->scene().timing.profile == TimingProfile::TimeOptimal);
  }

  void fastestTimingOfALongArmIsRefused() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/arm-100.json"), QSize(1400, 900), kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    testing::typeInto(testing::propertiesField(*window_, "/arm/torque_limit"), QStringLiteral("0.3"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(window_->document()->scene().arm.torqueLimit.has_value());
    QUndoStack* undo = window_->document()->undoStack();
    const int edits = undo->count();
    QAction* action = fastestTiming(*window_);
    QVERIFY(action != nullptr);
    action->trigger();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(undo->count(), edits);
    QVERIFY(window_->document()->scene().timing.profile != TimingProfile::TimeOptimal);
    const QString message = window_->statusBar()->currentMessage();
    QVERIFY2(message.contains(QStringLiteral("would have 100")), qPrintable(message));
  }

  void aTimeOptimalFileOfTooManyLinksIsRefusedBeforeItIsRetimed() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), QSize(1400, 900), kIdleWait);
    QVERIFY(window_ != nullptr);
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    // paper-motors.json (time-optimal) with 700 links: ≈ 5 s of retiming on the GUI thread
    QFile source(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"));
    QVERIFY(source.open(QIODevice::ReadOnly));
    QJsonObject scene = QJsonDocument::fromJson(source.readAll()).object();
    QJsonObject arm = scene.value("arm").toObject();
    arm["links"] = 700;
    scene["arm"] = arm;
    QTemporaryDir folder;
    QVERIFY(folder.isValid());
    const QString path = folder.filePath(QStringLiteral("long-time-optimal.plab.json"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(scene).toJson());
    file.close();
    const Scene before = window_->document()->scene();
    const long long retimes = retimeCount();
    QVERIFY(!window_->openFile(path));
    QCOMPARE(retimeCount(), retimes);  // refused before the retiming, not after it
    auto* box = window_->findChild<QMessageBox*>("loadErrorBox");
    QVERIFY(box != nullptr);
    QVERIFY2(box->informativeText().contains(QStringLiteral("at most %1 links").arg(workbenchRetimeLinks())) &&
                 box->informativeText().contains(QStringLiteral("would have 700")),
             qPrintable(box->informativeText()));
    box->close();
    QVERIFY(window_->document()->scene() == before);
  }

 private:
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiRetimeBudget)
#include "test_gui_retime_budget.moc"
