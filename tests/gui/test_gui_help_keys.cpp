// SPDX-License-Identifier: GPL-3.0-or-later
// Help menu and standard keys, with real key and mouse events: F1 lists every shortcut,
// About names the version, license and paper (the user guide: test_gui_user_guide),
// Ctrl+Y and Ctrl+Shift+Z redo, End jumps to the end, a click on the timeline's groove seeks
// there, the timeline and the speed box take keyboard focus. With POSTURELAB_SCREENSHOT_DIR
// set, the About box and the shortcuts list are saved there as PNGs (docs/).
#include <QtTest>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QLabel>
#include <QMenuBar>
#include <QSlider>
#include <QTableWidget>

#include <memory>

#include "app/gui/help_menu.hpp"
#include "app/gui/main_window.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/screenshots.hpp"
#include "support/top_level_widgets.hpp"
#include "widgets/posture_space_view.hpp"
#include "widgets/transport_bar.hpp"
#include <qcustomplot.h>

using namespace posturelab::gui;

namespace {

constexpr int kIdleWait = 60000;
/// How long a dialog may take to show [ms] (a hang guard).
constexpr int kDialogWait = 5000;

/// The visible top-level dialog named `name`, or nullptr after kDialogWait.
QDialog* waitForDialog(const char* name) { return posturelab::testing::waitForTopLevel<QDialog>(name, kDialogWait); }

/// `text` with every run of white space one space.
QString plainWords(const QString& text) { return text.simplified(); }

}  // namespace

class TestGuiHelpKeys : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_help_keys"));
  }

  void init() {
    window_ = posturelab::testing::startupWindow(QSize(1280, 720), kIdleWait,
                                                 posturelab::testing::Activation::Activate);
    QVERIFY(window_ != nullptr);
  }

  void cleanup() {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (qobject_cast<QDialog*>(w) != nullptr) w->close();
    window_.reset();
  }

  void f1ListsEveryShortcut() {
    QTest::keyClick(window_.get(), Qt::Key_F1);
    QDialog* dialog = waitForDialog("shortcutsDialog");
    QVERIFY(dialog != nullptr);
    auto* table = dialog->findChild<QTableWidget*>("shortcutsTable");
    QVERIFY(table != nullptr);
    QStringList keys;
    for (int r = 0; r < table->rowCount(); ++r) keys << table->item(r, 1)->text();
    // Every action of the window that has a shortcut is in the list, with all its keys.
    int actions = 0;
    for (const QAction* action : window_->findChildren<QAction*>()) {
      if (action->shortcuts().isEmpty() || action->text().isEmpty()) continue;
      ++actions;
      QStringList own;
      for (const QKeySequence& key : action->shortcuts()) own << key.toString(QKeySequence::NativeText);
      QVERIFY2(keys.contains(own.join(", ")), qPrintable(action->text() + ": " + own.join(", ")));
    }
    QVERIFY(actions >= 15);
    QVERIFY(keys.join(' ').contains("Ctrl+Y"));
    QVERIFY(keys.contains("F1"));
    QVERIFY(keys.contains("End"));
    posturelab::testing::saveShot(dialog, "shortcuts.png");
  }

  void ctrlShiftFFitsThePostureViews() {
    auto* view = window_->findChild<posturelab::widgets::PostureSpaceView*>("postureSpaceView");
    QVERIFY(view != nullptr);
    QCPAxis* a1 = view->plot()->axisRect(0)->axis(QCPAxis::atBottom);
    a1->setRange(5.0, 6.0);  // zoomed away from everything
    QVERIFY(!view->showsAllData());
    QTest::keyClick(window_.get(), Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(view->showsAllData());
    auto* action = window_->findChild<QAction*>("fitPostureAction");
    QVERIFY(action != nullptr);
    QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
    bool inViewMenu = false;
    for (QAction* menu : window_->menuBar()->actions())
      if (menu->menu() != nullptr && menu->menu()->actions().contains(action)) inViewMenu = menu->text() == QStringLiteral("&View");
    QVERIFY(inViewMenu);
  }

  void aboutNamesVersionLicenseAndPaper() {
    auto* help = window_->menuBar()->findChild<QMenu*>("helpMenu");
    QVERIFY(help != nullptr);
    // Open the menu with the keyboard (Alt+H) and pick About with its mnemonic (A).
    QTest::keyClick(window_.get(), Qt::Key_H, Qt::AltModifier);
    QTRY_VERIFY(help->isVisible());
    QTest::keyClick(help, Qt::Key_A);
    QDialog* about = waitForDialog("aboutDialog");
    QVERIFY(about != nullptr);
    const QString text = about->findChild<QLabel*>("aboutText")->text();
    QVERIFY(text.contains(QStringLiteral(POSTURELAB_VERSION)));
    QVERIFY(text.contains("GPL-3.0-or-later"));
    QVERIFY(text.contains("Dynamic Control of Curve-constrained Hyper-Redundant"));
    QVERIFY(text.contains("<i>Dynamic Control of Curve-constrained Hyper-Redundant Manipulators</i>"));
    QVERIFY2(plainWords(QString(text).remove(QRegularExpression("<[^>]*>"))).contains(HelpMenu::paperCitation()),
             qPrintable(text));
    for (const char* library : {"Qt ", "QCustomPlot", "Eigen", "Boost", "Box2D", "OMPL", "nlohmann-json", "CLI11"})
      QVERIFY2(text.contains(library), library);
    posturelab::testing::saveShot(about, "about.png");
  }

  // The README and both man pages' sources cite the paper in the About box's words.
  void readmeAndManPagesCiteThePaperAlike() {
    const QString citation = HelpMenu::paperCitation();
    QVERIFY(citation.startsWith("Dynamic Control of Curve-constrained Hyper-Redundant Manipulators."));
    const QDir source(QStringLiteral(POSTURELAB_SCENES_DIR "/.."));
    for (const char* name : {"README.md", "packaging/posturelab.h2m", "packaging/posturelab-cli.h2m"}) {
      QFile file(source.filePath(QString::fromLatin1(name)));
      QVERIFY2(file.open(QIODevice::ReadOnly), name);
      // Markdown emphasis and troff font changes are not words.
      const QString words = plainWords(QString::fromUtf8(file.readAll())
                                           .remove(QRegularExpression(R"(\\f[IRB]|\*)")));
      QVERIFY2(words.contains(citation), name);
    }
  }

  void ctrlYAndCtrlShiftZRedo() {
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    QAction* addCircle = nullptr;
    for (QAction* action : window_->findChildren<QAction*>()) {
      if (action->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y))) redo = action;
      if (action->shortcuts().contains(QKeySequence(QKeySequence::Undo))) undo = action;
      if (action->text().remove('&') == QLatin1String("Add circle")) addCircle = action;
    }
    QVERIFY(undo != nullptr && redo != nullptr && addCircle != nullptr);
    QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
    addCircle->trigger();  // an undoable edit
    QTRY_VERIFY(undo->isEnabled() && !redo->isEnabled());
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QTRY_VERIFY(redo->isEnabled());
    QTest::keyClick(window_.get(), Qt::Key_Y, Qt::ControlModifier);
    QTRY_VERIFY(!redo->isEnabled());
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QTRY_VERIFY(redo->isEnabled());
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY(!redo->isEnabled());
  }

  void endJumpsAndGrooveClickSeeks() {
    auto* bar = window_->findChild<posturelab::widgets::TransportBar*>("transportBar");
    QVERIFY(bar != nullptr && bar->duration() > 1.0);
    QTest::keyClick(window_.get(), Qt::Key_Home);
    QTRY_COMPARE(bar->time(), 0.0);
    QTest::keyClick(window_.get(), Qt::Key_End);
    QTRY_COMPARE(bar->time(), bar->duration());
    QTest::keyClick(window_.get(), Qt::Key_Home);
    QTRY_COMPARE(bar->time(), 0.0);
    // A click at three quarters of the groove seeks to about three quarters of T.
    QSlider* slider = bar->timelineSlider();
    const QPoint at(slider->width() * 3 / 4, slider->height() / 2);
    QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier, at);
    QTRY_VERIFY(std::abs(bar->time() - 0.75 * bar->duration()) < 0.1 * bar->duration());
  }

  void timelineAndSpeedTakeFocus() {
    auto* bar = window_->findChild<posturelab::widgets::TransportBar*>("transportBar");
    QCOMPARE(bar->timelineSlider()->focusPolicy(), Qt::StrongFocus);
    QCOMPARE(bar->speedSelector()->focusPolicy(), Qt::StrongFocus);
    bar->speedSelector()->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(bar->speedSelector()->hasFocus());
    QVERIFY(!bar->timelineSlider()->accessibleName().isEmpty());
    QVERIFY(!bar->speedSelector()->accessibleName().isEmpty());
  }

 private:
  posturelab::testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiHelpKeys)
#include "test_gui_help_keys.moc"
