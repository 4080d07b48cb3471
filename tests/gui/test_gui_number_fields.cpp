// SPDX-License-Identifier: GPL-3.0-or-later
// Every number field of the Properties panel takes and shows a value with the digits it needs:
// typed with real key events, shown after a file load, and left exactly as it was when the
// user only moves the focus through the fields; awkward values (1e-12, 123456.789, 0.1 + 0.2)
// in every field of the panel; a German desktop's decimal comma, with the file unchanged by it.

#include <QApplication>
#include <QLineEdit>
#include <QLocale>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <array>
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
  void awkwardValuesInEveryFieldStayExact();
  void germanDesktopTypesADecimalComma();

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

void TestGuiNumberFields::awkwardValuesInEveryFieldStayExact() {
  // The panel alone (no scene behind it, so nothing is fed back): every number field with a
  // circle, then a box obstacle and a waypoint shown. Each value in a field's range is typed
  // with real keys in the field's own notation; the field then holds that double exactly, and
  // clicking into it and tabbing out again emits no edit and changes no bit.
  const std::array<double, 4> awkward = {1e-12, 123456.789, 0.1 + 0.2, 2e-3 / 3.0};
  widgets::PropertiesPanel panel;
  panel.setValues(widgets::PropertiesValues{});
  panel.setWaypoint(0, Posture(0.1 + 0.2, -1e-12, 2.0 / 3.0));
  panel.resize(520, 1400);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.activateWindow();
  QSignalSpy edits(&panel, &widgets::PropertiesPanel::editRequested);
  QSignalSpy obstacleEdits(&panel, &widgets::PropertiesPanel::obstacleEdited);
  QSignalSpy waypointEdits(&panel, &widgets::PropertiesPanel::waypointEdited);
  const auto emitted = [&] { return edits.count() + obstacleEdits.count() + waypointEdits.count(); };
  int typed = 0, fields = 0, untyped = 0;
  for (const Obstacle& obstacle : {Obstacle{CircleObstacle{}, {}, {}}, Obstacle{BoxObstacle{}, {}, {}}}) {
    panel.setObstacle(0, obstacle);
    for (widgets::NumberSpinBox* box : panel.findChildren<widgets::NumberSpinBox*>()) {
      if (!box->isVisibleTo(&panel) || !box->isEnabled()) continue;
      ++fields;
      auto* edit = box->findChild<QLineEdit*>();
      QVERIFY(edit != nullptr);
      const int typedBefore = typed;
      for (const double value : awkward) {
        if (value < box->minimum() || value > box->maximum()) continue;
        const QString text = widgets::formatNumber(value, box->locale());
        // one edit, unless the field holds that value already (from the first obstacle's pass)
        const int expected = emitted() + (box->value() == value ? 0 : 1);
        typeInto(box, text);
        const QString where = box->objectName() + QLatin1Char(' ') + box->prefix() + text + box->suffix();
        QVERIFY2(box->value() == value, qPrintable(where + " holds " + QString::number(box->value(), 'g', 17)));
        QVERIFY2(emitted() == expected, qPrintable(where + ": " + QString::number(emitted() - expected) + " edits more"));
        QCOMPARE(box->cleanText(), text);
        // shown and read again without typing: the same bits, no edit
        QTest::mouseClick(edit, Qt::LeftButton, Qt::NoModifier, edit->rect().center());
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
        QVERIFY2(box->value() == value, qPrintable(where + " changed to " + QString::number(box->value(), 'g', 17)));
        QVERIFY2(emitted() == expected, qPrintable(where + ": an edit without typing"));
        ++typed;
      }
      if (typed == typedBefore) ++untyped;
    }
  }
  qInfo("%d values typed into %d fields", typed, fields);
  // 0.1 + 0.2 is in every field's range: each took one at least, most several
  QCOMPARE(untyped, 0);
  QVERIFY(fields >= 20);
  QVERIFY(typed >= 2 * fields);
}

void TestGuiNumberFields::germanDesktopTypesADecimalComma() {
  // The default locale before the window exists, as on a German desktop: the fields show and
  // take "0,5"; the file keeps "0.5"
  QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
  window_ = testing::windowOnFile(scenePath("arm-100.json"), QSize(1400, 900), kIdleWait);
  QVERIFY(window_ != nullptr);
  window_->activateWindow();
  widgets::NumberSpinBox* kp = field(*window_, "/controller/kp");
  widgets::NumberSpinBox* kv = field(*window_, "/controller/kv");
  QVERIFY(kp != nullptr && kv != nullptr);
  const bool german = kp->locale().decimalPoint() == QStringLiteral(",");
  const QString shownKp = kp->cleanText(), shownKv = kv->cleanText();
  typeInto(kp, QStringLiteral("0,5"));
  const bool idle = waitIdle();
  const double typed = std::get<double>(window_->document()->scene().controller.kp);
  const QString afterKp = kp->cleanText();
  const std::string json = sceneToJson(window_->document()->scene());
  window_.reset();
  QLocale::setDefault(QLocale::c());
  QVERIFY(german);
  QCOMPARE(shownKp, QStringLiteral("0,001"));
  QCOMPARE(shownKv, QStringLiteral("1E-05"));  // the locale's exponent mark
  QVERIFY(idle);
  QCOMPARE(typed, 0.5);
  QCOMPARE(afterKp, QStringLiteral("0,5"));
  QVERIFY2(json.find("0.5") != std::string::npos && json.find("0,5") == std::string::npos, json.substr(0, 400).c_str());
}

QTEST_MAIN(TestGuiNumberFields)
#include "test_gui_number_fields.moc"
