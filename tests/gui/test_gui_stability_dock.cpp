// SPDX-License-Identifier: GPL-3.0-or-later
// The Stability dock: the map of the paper scene arrives off the GUI thread, the suggestion is
// shown, dragging the scene-gains marker with real mouse events emits one gainsChosen with the
// gains under the cursor, Cancel stops a computation. POSTURELAB_SCREENSHOT_DIR keeps a picture.
#include <QtTest/QtTest>

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>

#include <qcustomplot.h>

#include <QDockWidget>
#include <QUndoStack>

#include "app/gui/document/scene_document.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/stability_dock.hpp"
#include "support/isolated_settings.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Clicks a button (a real mouse click) in the first pass of the event loop after it is
/// shown. The dock shows its Cancel button before it hands the map to its worker, so the
/// click comes before anything the worker can post: the map cannot finish first, however
/// fast the machine.
class ClickWhenShown : public QObject {
 public:
  explicit ClickWhenShown(QPushButton* button) : button_(button) { button->installEventFilter(this); }
  bool clicked() const { return clicked_; }
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == button_ && event->type() == QEvent::Show && !posted_) {
      posted_ = true;
      QMetaObject::invokeMethod(
          this,
          [this] {
            QTest::mouseClick(button_, Qt::LeftButton);
            clicked_ = true;
          },
          Qt::QueuedConnection);
    }
    return false;
  }

 private:
  QPushButton* button_;
  bool posted_ = false;
  bool clicked_ = false;
};

}  // namespace

class TestGuiStabilityDock : public QObject {
  Q_OBJECT

 private slots:
  void mapArrivesAndTheMarkerDrags() {
    StabilityDock dock;
    dock.resize(520, 480);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    dock.setScene(Scene::paperDefaults());
    QTRY_VERIFY_WITH_TIMEOUT(!dock.isComputing() && dock.map().has_value(), 60000);
    QCOMPARE(dock.map()->rho.size(), std::size_t(kStabilityDockGrid * kStabilityDockGrid));
    auto* suggestion = dock.findChild<QLabel*>("stabilitySuggestion");
    QVERIFY(suggestion->text().contains("Largest stable gains"));
    QVERIFY(dock.findChild<QPushButton*>("stabilityUseSuggestion")->isEnabled());
    if (const QByteArray dir = qgetenv("POSTURELAB_SCREENSHOT_DIR"); !dir.isEmpty())
      dock.grab().save(QString::fromLocal8Bit(dir) + "/stability-dock.png");

    // Drag the circle (the paper's 4, 0.02) up and to the right: one signal, on release.
    QSignalSpy chosen(&dock, &StabilityDock::gainsChosen);
    QCustomPlot* plot = dock.plot();
    const auto marker = dock.markerPixel();
    QVERIFY(marker.has_value());
    const QPoint from = marker->toPoint();
    const QPoint to = from + QPoint(40, -30);
    QTest::mousePress(plot, Qt::LeftButton, {}, from);
    QTest::mouseMove(plot, from + QPoint(20, -15));
    QTest::mouseMove(plot, to);
    QCOMPARE(chosen.count(), 0);
    QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
    QCOMPARE(chosen.count(), 1);
    const double kp = chosen.front().at(0).toDouble(), kv = chosen.front().at(1).toDouble();
    QVERIFY2(kp > 4.0 && kv > 0.02, qPrintable(QStringLiteral("%1 %2").arg(kp).arg(kv)));
    QVERIFY(std::abs(plot->xAxis->coordToPixel(kp) - to.x()) < 1.5);
    // A press away from the marker does not drag.
    QTest::mousePress(plot, Qt::LeftButton, {}, from + QPoint(-60, 60));
    QTest::mouseRelease(plot, Qt::LeftButton, {}, from + QPoint(-20, 20));
    QCOMPARE(chosen.count(), 1);
    // "Use" emits the suggestion.
    QTest::mouseClick(dock.findChild<QPushButton*>("stabilityUseSuggestion"), Qt::LeftButton);
    QCOMPARE(chosen.count(), 2);
  }

  void droppedGainsAreOneUndoStep() {
    // In the workbench: the dock follows the scene, a drop sets Kp and Kv, one Undo restores both.
    testing::IsolatedSettings settings;
    QVERIFY(settings.install("test_gui_stability_dock"));
    MainWindow window;
    window.setScene(Scene::paperDefaults(), QString());
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* dock = window.findChild<StabilityDock*>("stabilityView");
    QVERIFY(dock != nullptr);
    QVERIFY(window.findChild<QDockWidget*>("stabilityDock") != nullptr);
    window.findChild<QDockWidget*>("stabilityDock")->raise();
    QTRY_VERIFY_WITH_TIMEOUT(!dock->isComputing() && dock->map().has_value(), 60000);
    QUndoStack* stack = window.document()->undoStack();
    const int before = stack->count();
    emit dock->gainsChosen(5.0, 0.03);
    QCOMPARE(stack->count(), before + 1);
    auto gains = window.document()->scene().controllerSettings();
    QCOMPARE(gains->kp[0], 5.0);
    QCOMPARE(gains->kv[0], 0.03);
    stack->undo();
    gains = window.document()->scene().controllerSettings();
    QCOMPARE(gains->kp[0], 4.0);
    QCOMPARE(gains->kv[0], 0.02);
    if (const QByteArray dir = qgetenv("POSTURELAB_SCREENSHOT_DIR"); !dir.isEmpty()) {
      QVERIFY(window.waitUntilIdle(30000));
      QTRY_VERIFY_WITH_TIMEOUT(!dock->isComputing(), 60000);
      window.grab().save(QString::fromLocal8Bit(dir) + "/stability-window.png");
    }
  }

  void cancelStopsTheComputation() {
    StabilityDock dock;
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    Scene big = Scene::paperDefaults();
    big.arm.definition.links.assign(60, LinkDefinition{});  // a slower map
    big.path.waypoints = {Posture(0.0, 0.0, 0.0), Posture(0.3, 0.1, 0.2)};
    big.obstacles.clear();
    auto* cancel = dock.findChild<QPushButton*>("stabilityCancel");
    QVERIFY(cancel != nullptr);
    QVERIFY(!cancel->isVisible());
    ClickWhenShown user(cancel);
    dock.setScene(big);
    QTRY_VERIFY_WITH_TIMEOUT(user.clicked(), 60000);  // a hang guard
    QVERIFY(!cancel->isVisible());
    QVERIFY(!dock.isComputing());
    QVERIFY(!dock.map().has_value());
    QCOMPARE(dock.findChild<QLabel*>("stabilitySuggestion")->text(), QStringLiteral("Cancelled."));
  }
};

QTEST_MAIN(TestGuiStabilityDock)
#include "test_gui_stability_dock.moc"
