// SPDX-License-Identifier: GPL-3.0-or-later
// Real motors in the workbench, driven as a user drives it: the torque limit typed into
// Properties ▸ Arm, Simulation ▸ Fastest timing as one undoable edit (refused with the reason
// without a limit), the duration the retimed T shown read-only, the torque plot shading the
// stretches where the run saturated (with legend entries for the lines and the shading), a waypoint moved retiming it, and one joint's torque limit
// set through the joint selector (saved as an array, one undo step).

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>

#include "app/gui/document/scene_commands.hpp"
#include "app/gui/main_window.hpp"
#include "widgets/motor_legend_item.hpp"
#include "widgets/torque_plot.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "widgets/number_spin_box.hpp"
#include "widgets/properties_panel.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/properties_fields.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Hang guard for a run [ms]; not a timing limit.
constexpr int kIdleWait = 60000;

QAction* fastestTiming(MainWindow& window) {
  for (QAction* action : window.findChildren<QAction*>())
    if (action->text() == QStringLiteral("&Fastest timing")) return action;
  return nullptr;
}

/// The texts of the torque plot's legend entries for the motors, in legend order.
QStringList motorLegend(widgets::TorquePlot& plot) {
  QStringList texts;
  QCPLegend* legend = plot.motorLegend();
  for (int k = 0; k < legend->itemCount(); ++k)
    if (const auto* entry = dynamic_cast<const widgets::MotorLegendItem*>(legend->item(k))) texts << entry->text();
  return texts;
}

}  // namespace

class TestGuiMotors : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_motors"));
    QLocale::setDefault(QLocale::c());
  }
  void cleanup() { window_.reset(); }

  void fastestTimingIsOneUndoableEdit() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), QSize(1400, 900), kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    QUndoStack* undo = window_->document()->undoStack();
    QAction* action = fastestTiming(*window_);
    QVERIFY(action != nullptr);
    // Without a torque limit: refused, nothing changes.
    action->trigger();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(undo->count(), 0);
    QVERIFY(window_->document()->scene().timing.profile == TimingProfile::BangBang);
    // "none" is the torque limit's empty value; type 0.3 N·m.
    widgets::NumberSpinBox* limit = testing::propertiesField(*window_, "/arm/torque_limit");
    QVERIFY(limit != nullptr);
    QCOMPARE(limit->text(), QStringLiteral("none"));
    testing::typeInto(limit, QStringLiteral("0.3"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(undo->count(), 1);
    QVERIFY(window_->document()->scene().arm.torqueLimit.has_value());
    action->trigger();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(undo->count(), 2);
    const Scene& scene = window_->document()->scene();
    QVERIFY(scene.timing.profile == TimingProfile::TimeOptimal);
    const auto retimed = retimeScene(scene);
    QVERIFY2(retimed, retimed.error().c_str());
    QCOMPARE(scene.timing.duration, retimed->duration);
    QVERIFY(scene.timing.duration < 8.0);
    // The duration is the result: shown, not editable; the fraction is now editable.
    QVERIFY(!testing::propertiesField(*window_, "/timing/duration")->isEnabled());
    QVERIFY(testing::propertiesField(*window_, "/timing/torque_fraction")->isEnabled());
    // A slower fraction retimes: T grows as 1/√f without gravity.
    testing::typeInto(testing::propertiesField(*window_, "/timing/torque_fraction"), QStringLiteral("0.25"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(std::abs(window_->document()->scene().timing.duration / retimed->duration - 2.0) < 1e-9);
    undo->undo();
    undo->undo();
    QVERIFY(window_->document()->scene().timing.profile == TimingProfile::BangBang);
    QCOMPARE(window_->document()->scene().timing.duration, 8.0);
  }

  void statusBarShowsTheSaturatedShare() {
    // f = 1 leaves nothing for feedback: the feedforward run saturates, and the status bar says
    // how much of the run.
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), QSize(1400, 900),
                                    kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    testing::typeInto(testing::propertiesField(*window_, "/timing/torque_fraction"), QStringLiteral("1"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QLabel* contact = window_->findChild<QLabel*>(QStringLiteral("statusContact"));
    QVERIFY(contact != nullptr);
    QVERIFY2(contact->text().contains(QStringLiteral("saturated ")) && contact->text().contains(QStringLiteral("% of the run")),
             qPrintable(contact->text()));
  }

  void torquePlotShadesTheSaturatedStretches() {
    // f = 0.8 leaves a fifth of the limit for feedback: the feedforward run never saturates, no
    // shading; f = 1 saturates, and the torque plot shades where.
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), QSize(1400, 900),
                                    kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(window_->result() && window_->result()->runs.front().saturatedSteps);
    QCOMPARE(*window_->result()->runs.front().saturatedSteps, 0);
    QCOMPARE(window_->torquePlot()->saturatedIntervalCount(), 0);
    testing::typeInto(testing::propertiesField(*window_, "/timing/torque_fraction"), QStringLiteral("1"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    const SimulationRun& run = window_->result()->runs.front();
    QVERIFY(run.saturatedSteps && *run.saturatedSteps > 0);
    const int bands = window_->torquePlot()->saturatedIntervalCount();
    QVERIFY2(bands > 0, qPrintable(QString::number(bands)));
    // Each band is a stretch of rows with `saturated` > 0: no more bands than saturated rows.
    QVERIFY(bands <= *run.saturatedSteps);
    // The legend explains the lines and the shading, after the joints' entries.
    QCOMPARE(motorLegend(*window_->torquePlot()),
             QStringList({QStringLiteral("±limit"), QStringLiteral("±f·limit (τ_ff)"), QStringLiteral("saturated")}));
    // Undone to f = 0.8: no shading, no entry for it.
    window_->document()->undoStack()->undo();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QCOMPARE(window_->torquePlot()->saturatedIntervalCount(), 0);
    QCOMPARE(motorLegend(*window_->torquePlot()), QStringList({QStringLiteral("±limit"), QStringLiteral("±f·limit (τ_ff)")}));
  }

  void movingAWaypointRetimes() {
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), QSize(1400, 900), kIdleWait);
    QVERIFY(window_ != nullptr);
    const double before = window_->document()->scene().timing.duration;
    Posture moved = window_->document()->scene().path.waypoints[1];
    const Posture start = moved;
    moved[0] += 0.3;
    window_->document()->undoStack()->push(new WaypointMoveCommand(window_->document(), 1, start, moved, 0));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    const Scene& scene = window_->document()->scene();
    const auto retimed = retimeScene(scene);
    QVERIFY2(retimed, retimed.error().c_str());
    QCOMPARE(scene.timing.duration, retimed->duration);
    QVERIFY(scene.timing.duration != before);
  }

  void oneJointsTorqueLimitIsEditedSavedAndUndone() {
    // paper-motors.json: 0.3 N·m at every joint, time-optimal at f = 0.8.
    window_ = testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper-motors.json"), QSize(1400, 900), kIdleWait);
    QVERIFY(window_ != nullptr);
    window_->activateWindow();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    const Scene before = window_->document()->scene();
    QUndoStack* undo = window_->document()->undoStack();
    const int steps = undo->count();
    auto* joints = qobject_cast<QComboBox*>(window_->propertiesPanel()->editorFor(QStringLiteral("/arm/limit_joint")));
    QVERIFY(joints != nullptr);
    QCOMPARE(joints->currentText(), QStringLiteral("All joints"));
    QCOMPARE(joints->count(), 11);
    // Down three times with the keyboard: joint 3.
    joints->setFocus(Qt::TabFocusReason);
    for (int i = 0; i < 3; ++i) QTest::keyClick(joints, Qt::Key_Down);
    QCOMPARE(joints->currentText(), QStringLiteral("Joint 3"));
    widgets::NumberSpinBox* limit = testing::propertiesField(*window_, "/arm/torque_limit");
    QVERIFY(limit->isEnabled());
    QCOMPARE(limit->value(), 0.3);
    testing::typeInto(limit, QStringLiteral("0.45"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    // One undo step naming the joint; joint 3 (index 2) changed, the others kept; retimed.
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(undo->undoText(), QStringLiteral("Set joint 3 torque limit to 0.45 N·m"));
    const Scene& scene = window_->document()->scene();
    QVERIFY(scene.arm.torqueLimit && std::holds_alternative<std::vector<double>>(*scene.arm.torqueLimit));
    std::vector<double> expected(10, 0.3);
    expected[2] = 0.45;
    QVERIFY(std::get<std::vector<double>>(*scene.arm.torqueLimit) == expected);
    const auto retimed = retimeScene(scene);
    QVERIFY2(retimed, retimed.error().c_str());
    QCOMPARE(scene.timing.duration, retimed->duration);
    // The field stays on joint 3 after the edit; All joints shows joint 1's 0.3.
    QCOMPARE(joints->currentText(), QStringLiteral("Joint 3"));
    QCOMPARE(limit->value(), 0.45);
    // Saved: the file's arm.torque_limit is the array of 10.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("joint3.json"));
    QVERIFY(window_->saveFileAs(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonArray saved = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("arm")).toObject()
                                 .value(QStringLiteral("torque_limit")).toArray();
    QCOMPARE(saved.size(), 10);
    for (int j = 0; j < 10; ++j) QCOMPARE(saved.at(j).toDouble(), expected[static_cast<std::size_t>(j)]);
    // Undo: the number again, and the field shows it.
    undo->undo();
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(window_->document()->scene() == before);
    QCOMPARE(limit->value(), 0.3);
    // Back to all joints: typing there sets every joint to one number.
    for (int i = 0; i < 3; ++i) QTest::keyClick(joints, Qt::Key_Up);
    QCOMPARE(joints->currentText(), QStringLiteral("All joints"));
    testing::typeInto(limit, QStringLiteral("0.35"));
    QVERIFY(window_->waitUntilIdle(kIdleWait));
    QVERIFY(window_->document()->scene().arm.torqueLimit == std::optional<GainValue>(GainValue(0.35)));
  }

 private:
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiMotors)
#include "test_gui_motors.moc"
