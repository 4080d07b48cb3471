// SPDX-License-Identifier: GPL-3.0-or-later
// Every number field of the Properties panel takes and shows a value with the digits it needs:
// typed with real key events, shown after a file load, and left exactly as it was when the
// user only moves the focus through the fields.

#include <QApplication>
#include <QLineEdit>
#include <QLocale>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/gui/main_window.hpp"
#include "posturelab/io/scene_json.hpp"
#include "widgets/number_spin_box.hpp"
#include "widgets/properties_panel.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/properties_fields.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Hang guard for a run or a map [ms]; not a timing limit.
constexpr int kIdleWait = 60000;

QString scenePath(const char* file) { return QStringLiteral(POSTURELAB_SCENES_DIR "/") + QLatin1String(file); }

widgets::NumberSpinBox* field(MainWindow& window, const char* key) { return testing::propertiesField(window, key); }
using testing::typeInto;

}  // namespace

class TestGuiNumberFields : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanup() { window_.reset(); }

  void typedSmallGainIsSetExactly();
  void loadedSmallGainShowsScientific();
  void focusThroughEveryFieldChangesNothing();
  void localeDecimalPointInDisplayAndInput();

 private:
  bool waitIdle() { return window_->waitUntilIdle(kIdleWait); }
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

void TestGuiNumberFields::initTestCase() {
  QVERIFY(settings_.install("test_gui_number_fields"));
  QLocale::setDefault(QLocale::c());
}

void TestGuiNumberFields::typedSmallGainIsSetExactly() {
  window_ = testing::windowOnFile(scenePath("arm-100.json"), QSize(1400, 900), kIdleWait);
  QVERIFY(window_ != nullptr);
  window_->activateWindow();
  widgets::NumberSpinBox* kv = field(*window_, "/controller/kv");
  QVERIFY(kv != nullptr);
  typeInto(kv, QStringLiteral("0.000005"));
  QVERIFY(waitIdle());
  QCOMPARE(std::get<double>(window_->document()->scene().controller.kv), 5e-06);
  QUndoStack* undo = window_->document()->undoStack();
  QCOMPARE(undo->count(), 1);
  QCOMPARE(undo->text(0), QStringLiteral("Set Kv to 5e-06"));
  QCOMPARE(kv->cleanText(), QStringLiteral("5e-06"));
  // the other notation sets the same value again: no second edit
  typeInto(kv, QStringLiteral("5e-6"));
  QVERIFY(waitIdle());
  QCOMPARE(undo->count(), 1);
}

void TestGuiNumberFields::loadedSmallGainShowsScientific() {
  window_ = testing::windowOnFile(scenePath("arm-100.json"), QSize(1400, 900), kIdleWait);
  QVERIFY(window_ != nullptr);
  QCOMPARE(field(*window_, "/controller/kv")->cleanText(), QStringLiteral("1e-05"));
  QCOMPARE(field(*window_, "/controller/kp")->cleanText(), QStringLiteral("0.001"));
  QCOMPARE(field(*window_, "/arm/link_length")->cleanText(), QStringLiteral("0.008"));
  QCOMPARE(field(*window_, "/simulation/dt")->cleanText(), QStringLiteral("0.005"));
}

void TestGuiNumberFields::focusThroughEveryFieldChangesNothing() {
  window_ = testing::windowOnFile(scenePath("arm-100.json"), QSize(1400, 900), kIdleWait);
  QVERIFY(window_ != nullptr);
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  // the obstacle and waypoint groups shown too: click the overhead disc, select waypoint 2
  widgets::WorkspaceView* view = window_->workspaceView();
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->mapFromWorld(QPointF(0.3, 0.45)).toPoint());
  QCOMPARE(view->selectedObstacle(), 0);
  window_->selectWaypoint(1);
  QVERIFY(waitIdle());
  const Scene before = window_->document()->scene();
  const std::string json = sceneToJson(before);
  const auto boxes = window_->propertiesPanel()->findChildren<widgets::NumberSpinBox*>();
  int visited = 0;
  for (widgets::NumberSpinBox* box : boxes) {
    if (!box->isVisibleTo(window_.get()) || !box->isEnabled()) continue;
    auto* edit = box->findChild<QLineEdit*>();
    QVERIFY(edit != nullptr);
    QTest::mouseClick(edit, Qt::LeftButton, Qt::NoModifier, edit->rect().center());
    QVERIFY(box->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QVERIFY(!box->hasFocus());
    ++visited;
  }
  QVERIFY(waitIdle());
  // Kp, Kv, T, dt, L, m, g, torque and speed limit ("none"); the circle's centre x, y and
  // radius; the waypoint's a1, a2, α0 (the torque fraction is disabled without time-optimal)
  QCOMPARE(visited, 15);
  QCOMPARE(window_->document()->undoStack()->count(), 0);
  QVERIFY(window_->document()->scene() == before);
  QCOMPARE(sceneToJson(window_->document()->scene()), json);
}

void TestGuiNumberFields::localeDecimalPointInDisplayAndInput() {
  widgets::NumberSpinBox box;
  box.setLocale(QLocale(QLocale::German, QLocale::Germany));
  box.setRange(0.0, 1e6);
  box.setValue(0.08);
  QCOMPARE(box.cleanText(), QStringLiteral("0,08"));
  box.setValue(12345.5);
  QCOMPARE(box.cleanText(), QStringLiteral("12345,5"));  // no group separator
  box.show();
  QVERIFY(QTest::qWaitForWindowExposed(&box));
  box.activateWindow();
  typeInto(&box, QStringLiteral("0,000005"));
  QCOMPARE(box.value(), 5e-06);
  typeInto(&box, QStringLiteral("0.25"));  // C digits are understood too
  QCOMPARE(box.value(), 0.25);
}

QTEST_MAIN(TestGuiNumberFields)
#include "test_gui_number_fields.moc"
