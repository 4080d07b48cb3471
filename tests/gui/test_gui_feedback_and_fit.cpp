// SPDX-License-Identifier: GPL-3.0-or-later
// What a newcomer meets on a small screen, driven with real events: the workspace refits as the
// window is resized until the user zooms; a long status message keeps its advice and opens in
// full, and at a narrow width is drawn shortened in its middle with the advice whole; the memory refusal speaks of the workbench's fields and sets a dt that fits; a Shift-drag
// of a waypoint's tip turns α0 with the pointer and says so; no QCustomPlot layout warning at
// start or on a controller change.

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QStatusBar>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>

#include <cmath>
#include <memory>

#include <qcustomplot.h>

#include "app/gui/main_window.hpp"
#include "app/gui/message_status_bar.hpp"
#include "app/gui/presenters/status_bar_presenter.hpp"
#include "app/gui/runners/memory_error_dialog.hpp"
#include "app/gui/runners/simulation_runner.hpp"
#include "app/gui/stability_dock.hpp"
#include "posturelab/kinematics/serpenoid_curve.hpp"
#include "widgets/number_spin_box.hpp"
#include "widgets/properties_panel.hpp"
#include "widgets/workspace_view.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/screenshots.hpp"

using namespace posturelab;
using namespace posturelab::gui;

namespace {

/// Hang guard for a run or a map [ms]; not a timing limit.
constexpr int kIdleWait = 60000;

/// Messages Qt and QCustomPlot printed while installed.
QStringList* captured = nullptr;
void capture(QtMsgType, const QMessageLogContext&, const QString& message) {
  if (captured != nullptr) captured->append(message);
}

void sendMouse(QWidget* widget, QEvent::Type type, const QPointF& pixel, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
  QMouseEvent event(type, pixel, widget->mapToGlobal(pixel), button, buttons, modifiers);
  QApplication::sendEvent(widget, &event);
}

/// The top-level message box named `name`, or nullptr.
QMessageBox* messageBox(const char* name) {
  for (QWidget* widget : QApplication::topLevelWidgets())
    if (auto* box = qobject_cast<QMessageBox*>(widget); box && box->objectName() == QLatin1String(name) && box->isVisible())
      return box;
  return nullptr;
}

}  // namespace

class TestGuiFeedbackAndFit : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanup();

  void noLayoutWarningAtStartOrControllerChange();
  void resizeRefitsUntilTheUserZooms();
  void longStatusMessageKeepsItsAdviceAndOpensInFull();
  void narrowWindowShortensTheMessageNotItsAdvice();
  void memoryRefusalNamesTheFieldAndSetsAFittingDt();
  void shiftDragTurnsAlpha0WithThePointerAndSaysSo();
  void theTipSaysWhatADragDoesAndShiftChangesIt();
  void toolbarStaysPutAsTheUndoTextChanges();

 private:
  bool waitIdle() { return window_->waitUntilIdle(kIdleWait); }
  testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

void TestGuiFeedbackAndFit::initTestCase() {
  QVERIFY(settings_.install("test_gui_feedback_and_fit"));
  QLocale::setDefault(QLocale::c());
}

void TestGuiFeedbackAndFit::cleanup() {
  window_.reset();
  for (QWidget* widget : QApplication::topLevelWidgets())
    if (qobject_cast<QMessageBox*>(widget)) widget->close();
}

void TestGuiFeedbackAndFit::noLayoutWarningAtStartOrControllerChange() {
  QStringList messages;
  captured = &messages;
  const QtMessageHandler previous = qInstallMessageHandler(capture);
  window_ = testing::startupWindow(QSize(1280, 720), kIdleWait, testing::Activation::Activate);
  bool ok = window_ != nullptr;
  auto* dock = ok ? window_->findChild<StabilityDock*>("stabilityView") : nullptr;
  ok = ok && dock != nullptr;
  if (ok) ok = QTest::qWaitFor([dock] { return dock->map().has_value() && !dock->isComputing(); }, kIdleWait);
  if (ok) {
    // a controller change with the keyboard: Properties ▸ Controller ▸ Type, one down
    auto* type = qobject_cast<QComboBox*>(window_->propertiesPanel()->editorFor("/controller/type"));
    ok = type != nullptr;
    if (ok) {
      const int before = type->currentIndex();
      type->setFocus(Qt::TabFocusReason);
      QTest::keyClick(type, Qt::Key_Down);
      ok = type->currentIndex() != before && waitIdle() &&
           QTest::qWaitFor([dock] { return !dock->isComputing(); }, kIdleWait);
    }
  }
  qInstallMessageHandler(previous);
  captured = nullptr;
  QVERIFY(ok);
  for (const QString& message : messages)
    QVERIFY2(!message.contains("QCPLayout") && !message.contains("Invalid element index"), qPrintable(message));
  // the map's legend is opaque: readable over the dark red of the unstable region
  QVERIFY(dock->plot()->legend != nullptr);
  QCOMPARE(dock->plot()->legend->brush().color().alpha(), 255);
}

void TestGuiFeedbackAndFit::resizeRefitsUntilTheUserZooms() {
  window_ = testing::startupWindow(QSize(1920, 1080), kIdleWait);
  QVERIFY(window_ != nullptr);
  widgets::WorkspaceView* view = window_->workspaceView();
  const auto fitted = [view] { return widgets::fitWorkspace(view->sceneBounds(), QSizeF(view->size())).pixelsPerMetre; };
  QCOMPARE(view->pixelsPerMetre(), fitted());
  const double large = view->pixelsPerMetre();
  window_->resize(1280, 720);
  QTRY_VERIFY_WITH_TIMEOUT(view->pixelsPerMetre() != large, kIdleWait);
  QVERIFY(view->followsFit());
  QCOMPARE(view->pixelsPerMetre(), fitted());
  QVERIFY(view->pixelsPerMetre() < large);

  // one wheel notch: the user's zoom stays through the next resize
  const QPointF centre(view->width() / 2.0, view->height() / 2.0);
  QWheelEvent wheel(centre, view->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  QVERIFY(!view->followsFit());
  const double zoomed = view->pixelsPerMetre();
  const QSize small = view->size();
  window_->resize(1600, 900);
  QTRY_VERIFY_WITH_TIMEOUT(view->size() != small, kIdleWait);
  QCOMPARE(view->pixelsPerMetre(), zoomed);

  // F fits again, and from then on resizes refit again
  view->setFocus();
  QTest::keyClick(view, Qt::Key_F);
  QVERIFY(view->followsFit());
  const QSize before = view->size();
  window_->resize(1280, 720);
  QTRY_VERIFY_WITH_TIMEOUT(view->size() != before, kIdleWait);
  QCOMPARE(view->pixelsPerMetre(), fitted());
}

void TestGuiFeedbackAndFit::longStatusMessageKeepsItsAdviceAndOpensInFull() {
  window_ = testing::startupWindow(QSize(1280, 720), kIdleWait);
  QVERIFY(window_ != nullptr);
  auto* presenter = window_->findChild<StatusBarPresenter*>();
  QVERIFY(presenter != nullptr);
  const QString message = QStringLiteral(
      "Feedforward diverged at step 74 (t = 0.37 s): joint 8 ran away; spectral radius 1.0042 at the start "
      "exceeds 1 for feedforward under semi-implicit Euler at this dt, so use a smaller dt or raise Kv");
  presenter->showMessage(message);
  QStatusBar* bar = window_->statusBar();
  const QString shown = bar->currentMessage();
  QCOMPARE(shown, message);
  QCOMPARE(bar->toolTip(), message);
  // the labels that matter least made room for it
  auto* fps = bar->findChild<QLabel*>("statusFps");
  QVERIFY(fps != nullptr);
  QVERIFY(!fps->isVisibleTo(bar));
  auto* details = bar->findChild<QToolButton*>("statusDetails");
  QVERIFY(details != nullptr);
  QVERIFY(details->isVisible());
  QTest::mouseClick(details, Qt::LeftButton);
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT((box = messageBox("statusMessageDetails")) != nullptr, kIdleWait);
  QCOMPARE(box->text(), message);
  box->close();
  // a short message is shown whole, without the button
  presenter->showMessage(QStringLiteral("Saved"));
  QCOMPARE(bar->currentMessage(), QStringLiteral("Saved"));
  QVERIFY(!details->isVisible());
  QVERIFY(fps->isVisibleTo(bar));
}

void TestGuiFeedbackAndFit::narrowWindowShortensTheMessageNotItsAdvice() {
  window_ = testing::startupWindow(QSize(900, 700), kIdleWait, testing::Activation::Activate);
  QVERIFY(window_ != nullptr);
  window_->resize(760, 700);
  auto* bar = qobject_cast<MessageStatusBar*>(window_->statusBar());
  auto* presenter = window_->findChild<StatusBarPresenter*>();
  QVERIFY(bar != nullptr && presenter != nullptr);
  const QString advice = QStringLiteral("use a smaller dt or raise Kv");
  const QString message = QStringLiteral(
                              "Feedforward diverged at step 74 (t = 0.37 s): joint 8 ran away; spectral radius 1.0042 "
                              "at the start exceeds 1 for feedforward under semi-implicit Euler at this dt, so ") +
                          advice;
  presenter->showMessage(message);
  QCOMPARE(bar->currentMessage(), message);  // the message itself stays whole
  QVERIFY(bar->isShortened());
  const QString shown = bar->shownMessage();
  qInfo("%d px for the message: \"%s\"", bar->messageRect().width(), qPrintable(shown));
  QVERIFY2(shown.endsWith(advice), qPrintable(shown));
  QVERIFY2(shown.startsWith(QStringLiteral("Feedforward")), qPrintable(shown));
  QVERIFY2(shown.contains(QChar(0x2026)), qPrintable(shown));
  QVERIFY(bar->fontMetrics().horizontalAdvance(shown) <= bar->messageRect().width());
  QCOMPARE(bar->toolTip(), message);
  testing::saveShot(window_.get(), QStringLiteral("status-shortened.png"));
  // a click on the shortened message opens it whole
  QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->messageRect().center());
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT((box = messageBox("statusMessageDetails")) != nullptr, kIdleWait);
  QCOMPARE(box->text(), message);
  box->close();
  QTRY_VERIFY_WITH_TIMEOUT(messageBox("statusMessageDetails") == nullptr, kIdleWait);
  // a message written to the bar directly (the exporters do) keeps its reason at the end too
  const QString reason = QStringLiteral("No space left on device");
  const QString failed = QStringLiteral("Could not write /home/someone/Documents/posturelab/exports/"
                                        "a-rather-long-folder-name/and-another-one/torques-of-the-paper-scene.png: ") +
                         reason;
  bar->showMessage(failed, StatusBarPresenter::kMessageMilliseconds);
  QVERIFY(bar->isShortened());
  QVERIFY2(bar->shownMessage().endsWith(QStringLiteral(": ") + reason), qPrintable(bar->shownMessage()));
  QVERIFY2(bar->shownMessage().startsWith(QStringLiteral("Could not write")), qPrintable(bar->shownMessage()));
  QCOMPARE(bar->toolTip(), failed);
  // and a short one is drawn as it is, without a tooltip
  bar->showMessage(QStringLiteral("Saved"), StatusBarPresenter::kMessageMilliseconds);
  QVERIFY(!bar->isShortened());
  QCOMPARE(bar->shownMessage(), QStringLiteral("Saved"));
  QVERIFY(bar->toolTip().isEmpty());
}

void TestGuiFeedbackAndFit::memoryRefusalNamesTheFieldAndSetsAFittingDt() {
  window_ = testing::startupWindow(QSize(1280, 720), kIdleWait, testing::Activation::Activate);
  QVERIFY(window_ != nullptr);
  // dt = 1 µs over the paper's 8 s: 8 000 001 rows of 89 values, ≈ 5.7 GB
  auto* dt = qobject_cast<QAbstractSpinBox*>(window_->propertiesPanel()->editorFor("/simulation/dt"));
  QVERIFY(dt != nullptr);
  dt->setFocus(Qt::MouseFocusReason);
  QTest::keyClick(dt, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(dt, QStringLiteral("1e-6"));
  QTest::keyClick(dt, Qt::Key_Return);
  QCOMPARE(window_->document()->scene().simulation.dt, 1e-6);
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT((box = messageBox("memoryErrorBox")) != nullptr, kIdleWait);
  const QString text = box->text() + QLatin1Char('\n') + box->informativeText();
  QVERIFY2(text.contains(QStringLiteral("Step dt")), qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("2 GiB")), qPrintable(text));
  QVERIFY2(!text.contains(QStringLiteral("--")) && !text.contains(QStringLiteral("/simulation")), qPrintable(text));
  const std::optional<double> fitting = fittingTimeStep(window_->document()->scene(), kWorkbenchMemoryLimit);
  QVERIFY(fitting.has_value());
  QCOMPARE(*fitting, 5e-6);
  auto* use = box->findChild<QPushButton*>("useFittingTimeStep");
  QVERIFY(use != nullptr);
  QCOMPARE(use->text(), QStringLiteral("Use dt = 5e-06 s"));
  QTest::mouseClick(use, Qt::LeftButton);
  // the fitting run is 1.6 M steps: not waited for, cancelled before it starts
  window_->simulationRunner()->cancel();
  QCOMPARE(window_->document()->scene().simulation.dt, 5e-6);
  QUndoStack* undo = window_->document()->undoStack();
  QCOMPARE(undo->count(), 2);
  QCOMPARE(undo->text(1), QStringLiteral("Set time step to 5e-06 s"));
  QTRY_VERIFY_WITH_TIMEOUT(messageBox("memoryErrorBox") == nullptr, kIdleWait);
}

void TestGuiFeedbackAndFit::shiftDragTurnsAlpha0WithThePointerAndSaysSo() {
  window_ = testing::startupWindow(QSize(1400, 900), kIdleWait);
  QVERIFY(window_ != nullptr);
  const Scene before = window_->document()->scene();
  const int k = static_cast<int>(before.path.waypoints.size()) - 1;
  window_->selectWaypoint(k);
  QVERIFY(waitIdle());
  widgets::WorkspaceView* view = window_->workspaceView();
  QVERIFY(view->frame().waypointArm.size() >= 2);
  const QPointF base(before.arm.base.x(), before.arm.base.y());
  const QPointF tip = view->frame().waypointArm.back();
  const Posture start = before.path.waypoints[static_cast<std::size_t>(k)];
  const double ell = before.linkLengths().sum();
  // the pointer turned about the base by `turn` [rad], on the circle through the tip
  const auto turned = [&](double turn) {
    const QPointF r = tip - base;
    const double c = std::cos(turn), s = std::sin(turn);
    return view->mapFromWorld(base + QPointF(c * r.x() - s * r.y(), s * r.x() + c * r.y()));
  };
  constexpr double kTurn = -0.05;
  constexpr int kSteps = 10;
  const QPointF from = view->mapFromWorld(tip);
  sendMouse(view, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton, Qt::ShiftModifier);
  sendMouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
  for (int step = 1; step <= kSteps; ++step)
    sendMouse(view, QEvent::MouseMove, turned(kTurn * step / kSteps), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
  const QString during = window_->statusBar()->currentMessage() + window_->statusBar()->toolTip();
  sendMouse(view, QEvent::MouseButtonRelease, turned(kTurn), Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
  QVERIFY(waitIdle());
  QVERIFY2(during.contains(QStringLiteral("Shift-drag")), qPrintable(during));
  const Posture after = window_->document()->scene().path.waypoints[static_cast<std::size_t>(k)];
  qInfo("α0 %.6f → %.6f rad for a turn of %.3f rad", start[kAlpha0], after[kAlpha0], kTurn);
  // α0 turns with the pointer (the mapping is exact up to float pixel positions)
  QVERIFY(std::abs(after[kAlpha0] - (start[kAlpha0] + kTurn)) < 1e-4);
  QVERIFY((serpenoidEndPoint(after, ell) - serpenoidEndPoint(start, ell)).norm() < 1e-9);
  QCOMPARE(window_->document()->undoStack()->count(), 1);

  // 5 rad leave the reachable interval (at most 2·J0⁻¹(0) ≈ 4.81 rad wide): held at its end,
  // and the view says so
  const QPointF ghostTip = view->frame().waypointArm.back();
  const QPointF press = view->mapFromWorld(ghostTip);
  sendMouse(view, QEvent::MouseButtonPress, press, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
  const QPointF r = ghostTip - base;
  for (int step = 1; step <= 2 * kSteps; ++step) {
    const double turn = 5.0 * step / (2 * kSteps);
    const double c = std::cos(turn), s = std::sin(turn);
    sendMouse(view, QEvent::MouseMove, view->mapFromWorld(base + QPointF(c * r.x() - s * r.y(), s * r.x() + c * r.y())),
              Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
  }
  QVERIFY(view->chrome().unreachable);
  QVERIFY2(view->chrome().unreachableMessage.contains(QStringLiteral("outside the reachable")),
           qPrintable(view->chrome().unreachableMessage));
  sendMouse(view, QEvent::MouseButtonRelease, press, Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
  QVERIFY(waitIdle());
}

void TestGuiFeedbackAndFit::theTipSaysWhatADragDoesAndShiftChangesIt() {
  window_ = testing::startupWindow(QSize(1400, 900), kIdleWait, testing::Activation::Activate);
  QVERIFY(window_ != nullptr);
  window_->selectWaypoint(static_cast<int>(window_->document()->scene().path.waypoints.size()) - 1);
  QVERIFY(waitIdle());
  widgets::WorkspaceView* view = window_->workspaceView();
  QVERIFY(view->frame().waypointArm.size() >= 2);
  const QPoint tip = view->mapFromWorld(view->frame().waypointArm.back()).toPoint();
  view->setFocus(Qt::MouseFocusReason);
  // the pointer comes to rest on the tip: what a drag does, and that Shift turns α0
  QTest::mouseMove(view, tip + QPoint(30, 30));
  QTest::mouseMove(view, tip);
  QTRY_VERIFY_WITH_TIMEOUT(window_->statusBar()->currentMessage().startsWith(QStringLiteral("Drag the tip")), kIdleWait);
  QVERIFY2(window_->statusBar()->currentMessage().contains(QStringLiteral("Shift")),
           qPrintable(window_->statusBar()->currentMessage()));
  // Shift held there: what the Shift-drag does; released: the plain drag again
  QTest::keyPress(view, Qt::Key_Shift);
  QTRY_VERIFY_WITH_TIMEOUT(window_->statusBar()->currentMessage().startsWith(QStringLiteral("Shift held")), kIdleWait);
  QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("α0")));
  QTest::keyRelease(view, Qt::Key_Shift);
  QTRY_VERIFY_WITH_TIMEOUT(window_->statusBar()->currentMessage().startsWith(QStringLiteral("Drag the tip")), kIdleWait);
  // nothing was edited by hovering
  QCOMPARE(window_->document()->undoStack()->count(), 0);
}

void TestGuiFeedbackAndFit::toolbarStaysPutAsTheUndoTextChanges() {
  window_ = testing::startupWindow(QSize(1280, 720), kIdleWait, testing::Activation::Activate);
  QVERIFY(window_ != nullptr);
  auto* tools = window_->findChild<QToolBar*>();
  QVERIFY(tools != nullptr);
  QWidget* compare = tools->widgetForAction(window_->compareAction());
  QVERIFY(compare != nullptr);
  const int before = compare->x();
  // one undoable edit with the keyboard: Kp one step up
  auto* kp = qobject_cast<QAbstractSpinBox*>(window_->propertiesPanel()->editorFor("/controller/kp"));
  QVERIFY(kp != nullptr);
  kp->setFocus(Qt::TabFocusReason);
  QTest::keyClick(kp, Qt::Key_Up);
  QVERIFY(waitIdle());
  QCOMPARE(window_->document()->undoStack()->count(), 1);
  QCoreApplication::processEvents();
  QCOMPARE(compare->x(), before);
  QToolButton* undo = nullptr;
  for (auto* button : tools->findChildren<QToolButton*>())
    if (button->text() == QStringLiteral("Undo")) undo = button;
  QVERIFY(undo != nullptr);
  QVERIFY(undo->isEnabled());
  QVERIFY2(undo->toolTip().startsWith(QStringLiteral("Undo Set Kp")), qPrintable(undo->toolTip()));
  QTest::mouseClick(undo, Qt::LeftButton);
  QVERIFY(waitIdle());
  QCOMPARE(window_->document()->undoStack()->index(), 0);
}

QTEST_MAIN(TestGuiFeedbackAndFit)
#include "test_gui_feedback_and_fit.moc"
