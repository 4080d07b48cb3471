// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/monkey/monkey.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QTimer>
#include <QWheelEvent>

#include <qcustomplot.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <execinfo.h>
#include <pthread.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include "app/gui/main_window.hpp"
#include "app/gui/scene_locations.hpp"
#include "widgets/workspace_view.hpp"

namespace posturelab::gui {
namespace {

// ---- what the monkey watches: warnings, and the event loop turning ----

std::mutex gMessagesMutex;
QStringList gOurWarnings;         ///< guarded by gMessagesMutex
QtMessageHandler gPreviousHandler = nullptr;
std::atomic<long long> gLastTurn{0};     ///< steady clock [ms] of the last event-loop turn
std::atomic<long long> gLastTurnCpu{0};  ///< the GUI thread's CPU time [ms] at the last turn
std::atomic<int> gEventNumber{0};
std::atomic<long long> gLongestBusy{0};  ///< most GUI-thread CPU time [ms] seen without a turn
std::atomic<int> gLongestBusyEvent{0};   ///< the event after which it was seen

long long nowMilliseconds() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// CPU time [ms] consumed so far by the thread whose CPU clock is `clock`.
long long cpuMilliseconds(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return static_cast<long long>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

/// Notes of the platform plugin (offscreen: "This plugin does not support …") say what the
/// platform cannot do, not that the program is wrong.
bool isPlatformNote(const QMessageLogContext& context, const QString& message) {
  const QString category = QString::fromLatin1(context.category ? context.category : "");
  return category.startsWith(QLatin1String("qt.qpa")) || message.startsWith(QLatin1String("This plugin does not support"));
}

void monkeyMessageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if ((type == QtWarningMsg || type == QtCriticalMsg || type == QtFatalMsg) && !isPlatformNote(context, message)) {
    std::lock_guard<std::mutex> lock(gMessagesMutex);
    gOurWarnings << QStringLiteral("after event %1: %2").arg(gEventNumber.load()).arg(message);
  }
  if (gPreviousHandler != nullptr) gPreviousHandler(type, context, message);
}

// ---- the GUI thread's stack at a hang ----

/// The descriptors the stack goes to (stderr and the log), set before the signal is sent.
std::atomic<int> gStackLogDescriptor{-1};
std::atomic<bool> gStackWritten{false};

/// Runs on the GUI thread when the watchdog signals it: writes its call stack (addresses and
/// mangled names; `c++filt` reads them) to stderr and the log. backtrace() is not promised to
/// be async-signal-safe, but it is loaded before (see installStackDump) and the process ends
/// right after: a stack that names the busy function is worth the small risk at a hang.
void writeGuiStack(int /*signal*/) {
  void* frames[64];
  const int count = backtrace(frames, 64);
  static const char kHeader[] = "posturelab: --monkey: the GUI thread's stack at the hang:\n";
  for (int fd : {STDERR_FILENO, gStackLogDescriptor.load()}) {
    if (fd < 0) continue;
    (void)!write(fd, kHeader, sizeof kHeader - 1);
    backtrace_symbols_fd(frames, count, fd);
  }
  gStackWritten = true;
}

/// The signal the watchdog sends the GUI thread for its stack.
int stackSignal() { return SIGRTMIN + 1; }

void installStackDump() {
  void* warmUp[1];
  backtrace(warmUp, 1);  // loads libgcc's unwinder now, not inside the signal handler
  struct sigaction action {};
  action.sa_handler = writeGuiStack;
  sigemptyset(&action.sa_mask);
  sigaction(stackSignal(), &action, nullptr);
}

/// A thread that ends the process (exit kMonkeyHung) when the event loop stays still too long:
/// the GUI thread computed for kMonkeyHangMilliseconds (· kMonkeyBuildSlowdown) of its own CPU
/// time without turning it (busy), or it did not turn for kMonkeyBlockedMilliseconds (the
/// same) whatever the CPU (blocked). CPU time, not wall time, for the busy case: on a loaded
/// machine (other tests, a sanitizer build beside it) a 0.3 s slice can take 2 s of wall
/// time, and that is the machine, not the workbench.
/// Constructed on the GUI thread.
class Watchdog {
 public:
  explicit Watchdog(std::FILE* log)
      : log_(log), guiClock_(currentThreadClock()), guiThread_(pthread_self()), thread_([this] { watch(); }) {
    installStackDump();
  }
  ~Watchdog() {
    stop_ = true;
    thread_.join();
  }

 private:
  void watch() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const long long still = nowMilliseconds() - gLastTurn.load();
      const long long busy = cpuMilliseconds(guiClock_) - gLastTurnCpu.load();
      if (busy > gLongestBusy.load()) {
        gLongestBusy = busy;
        gLongestBusyEvent = gEventNumber.load();
      }
      if (busy > kMonkeyHangMilliseconds * kMonkeyBuildSlowdown ||
          still > kMonkeyBlockedMilliseconds * kMonkeyBuildSlowdown) {
        char line[240];
        std::snprintf(line, sizeof line,
                      "posturelab: --monkey: hung: the event loop did not turn for %lld ms (%lld ms of the GUI "
                      "thread's CPU time) after event %d\n",
                      still, busy, gEventNumber.load());
        std::fputs(line, stderr);
        if (log_ != nullptr) {
          std::fputs(line, log_);
          std::fflush(log_);
          gStackLogDescriptor = fileno(log_);
        }
        // What the GUI thread is doing: its stack, written by itself (at most 1 s to do it).
        pthread_kill(guiThread_, stackSignal());
        for (int wait = 0; wait < 100 && !gStackWritten; ++wait)
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::_Exit(kMonkeyHung);
      }
    }
  }
  static clockid_t currentThreadClock() {
    clockid_t clock = CLOCK_THREAD_CPUTIME_ID;
    pthread_getcpuclockid(pthread_self(), &clock);
    return clock;
  }
  std::FILE* log_;
  clockid_t guiClock_;
  pthread_t guiThread_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// ---- the events ----

class Monkey {
 public:
  Monkey(MainWindow& window, const MonkeyOptions& options, std::FILE* log)
      : window_(window), random_(options.seed), log_(log) {
    // The scene File ▸ Open gets: a copy of the paper scene in the scratch folder.
    QFile::copy(defaultScenePath(), scratch_.filePath(QStringLiteral("open-me.plab.json")));
  }

  /// One random event; the modal dialogs it may open are answered by answerDialogs().
  void step() {
    const int number = ++gEventNumber;
    const int pick = below(100);
    if (pick < 28)
      click(number);
    else if (pick < 46)
      drag(number);
    else if (pick < 50)
      wheel(number);
    else if (pick < 64)
      key(number);
    else if (pick < 74)
      menuAction(number);
    else if (pick < 84)
      spinEdit(number);
    else if (pick < 89)
      undoStorm(number);
    else if (pick < 95)
      moveDock(number);
    else
      resizeWindow(number);
  }

  /// Answers whatever modal dialog is up (called from a timer, also inside dialogs' own loops).
  void answerDialogs() {
    QWidget* modal = QApplication::activeModalWidget();
    if (modal == nullptr) {
      // Window-modal boxes opened with open() are not "active modal" on every platform.
      for (QWidget* top : QApplication::topLevelWidgets())
        if (top->isVisible() && qobject_cast<QDialog*>(top) != nullptr && top != &window_) modal = top;
      const auto boxes = window_.findChildren<QDialog*>();
      for (QDialog* dialog : boxes)
        if (dialog->isVisible() && dialog->isModal()) modal = dialog;
    }
    if (modal == nullptr) return;
    if (auto* files = qobject_cast<QFileDialog*>(modal)) {
      // A dialog that did not take the answer (a path it refuses) is closed on the next turn.
      if (files == lastAnswered_) {
        write(QStringLiteral("  dialog: file dialog \"%1\" did not take the path; closed").arg(files->windowTitle()));
        files->reject();
        return;
      }
      lastAnswered_ = files;
      QString name;
      if (files->acceptMode() == QFileDialog::AcceptOpen) {
        name = QStringLiteral("open-me.plab.json");
      } else {
        const QString suffix = files->defaultSuffix().isEmpty() ? QStringLiteral("out") : files->defaultSuffix();
        name = QStringLiteral("saved-%1.%2").arg(gEventNumber.load()).arg(suffix);
      }
      // The file-name field itself (the dialog's model loads folders asynchronously, so a
      // selectFile() of another folder's file may not be applied yet when accept() reads it).
      files->setDirectory(scratch_.path());
      if (auto* edit = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
        edit->setText(name);
      else
        files->selectFile(name);
      write(QStringLiteral("  dialog: file dialog \"%1\" answered %2").arg(files->windowTitle(), name));
      static_cast<QDialog*>(files)->accept();  // QFileDialog::accept is protected; QDialog's is public
      return;
    }
    if (auto* box = qobject_cast<QMessageBox*>(modal)) {
      const auto buttons = box->buttons();
      if (!buttons.isEmpty()) {
        QAbstractButton* button = buttons[below(static_cast<int>(buttons.size()))];
        write(QStringLiteral("  dialog: message box \"%1\": %2").arg(box->windowTitle(), button->text()));
        button->click();
        return;
      }
    }
    if (auto* dialog = qobject_cast<QDialog*>(modal)) {
      write(QStringLiteral("  dialog: \"%1\" closed").arg(dialog->windowTitle()));
      dialog->reject();
    }
  }

 private:
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random_); }

  void write(const QString& line) {
    if (log_ == nullptr) return;
    std::fputs(line.toUtf8().constData(), log_);
    std::fputc('\n', log_);
    std::fflush(log_);
  }

  /// The views: the workspace, every plot (posture space, torques, errors, stability) and,
  /// now and then, any visible widget of the window (toolbar buttons, docks' title bars).
  QWidget* someView() {
    std::vector<QWidget*> views{window_.workspaceView()};
    for (QCustomPlot* plot : window_.findChildren<QCustomPlot*>())
      if (plot->isVisible()) views.push_back(plot);
    if (below(5) == 0) {
      std::vector<QWidget*> all;
      for (QWidget* widget : window_.findChildren<QWidget*>())
        if (widget->isVisible() && widget->isEnabled() && !qobject_cast<QMenu*>(widget)) all.push_back(widget);
      if (!all.empty()) return all[static_cast<std::size_t>(below(static_cast<int>(all.size())))];
    }
    QWidget* view = views[static_cast<std::size_t>(below(static_cast<int>(views.size())))];
    return view->isVisible() ? view : window_.workspaceView();
  }

  QPoint somePoint(QWidget* widget) {
    return QPoint(below(std::max(1, widget->width())), below(std::max(1, widget->height())));
  }

  Qt::KeyboardModifiers someModifiers() {
    const int pick = below(8);
    return pick == 0 ? Qt::ShiftModifier : pick == 1 ? Qt::ControlModifier : Qt::NoModifier;
  }

  static QString nameOf(QWidget* widget) {
    return QStringLiteral("%1%2").arg(QString::fromLatin1(widget->metaObject()->className()),
                                      widget->objectName().isEmpty() ? QString() : "#" + widget->objectName());
  }

  /// A field as the user sees it: its class and objectName, and the label of its form row with
  /// the title of the group around it (`NumberSpinBox "Simulation ▸ Step dt"`), so that the log
  /// says which value an edit changed.
  static QString fieldNameOf(QWidget* field) {
    QString label;
    for (QWidget* parent = field->parentWidget(); parent != nullptr && label.isEmpty(); parent = parent->parentWidget())
      for (QFormLayout* form : parent->findChildren<QFormLayout*>())
        if (auto* text = qobject_cast<QLabel*>(form->labelForField(field))) {
          label = text->text();
          if (auto* group = qobject_cast<QGroupBox*>(form->parentWidget()))
            label = QStringLiteral("%1 ▸ %2").arg(group->title(), label);
          break;
        }
    if (label.isEmpty() && !field->accessibleName().isEmpty()) label = field->accessibleName();
    return label.isEmpty() ? nameOf(field) : QStringLiteral("%1 \"%2\"").arg(nameOf(field), label);
  }

  void click(int number) {
    QWidget* view = someView();
    const QPoint at = somePoint(view);
    const Qt::MouseButton button = below(6) == 0 ? Qt::RightButton : Qt::LeftButton;
    const bool twice = below(6) == 0;
    write(QStringLiteral("%1 click %2 %3 at %4,%5%6")
              .arg(number)
              .arg(button == Qt::RightButton ? "right" : "left", nameOf(view))
              .arg(at.x())
              .arg(at.y())
              .arg(twice ? " (double)" : ""));
    QPointer<QWidget> guard(view);
    if (twice)
      QTest::mouseDClick(view, button, someModifiers(), at);
    else
      QTest::mouseClick(view, button, someModifiers(), at);
    if (guard && button == Qt::RightButton) closePopups();
  }

  void drag(int number) {
    QWidget* view = someView();
    QPoint at = somePoint(view);
    const QPoint to = somePoint(view);
    const int steps = 2 + below(12);
    write(QStringLiteral("%1 drag %2 from %3,%4 to %5,%6 in %7 moves")
              .arg(number)
              .arg(nameOf(view))
              .arg(at.x())
              .arg(at.y())
              .arg(to.x())
              .arg(to.y())
              .arg(steps));
    QPointer<QWidget> guard(view);
    const Qt::KeyboardModifiers modifiers = someModifiers();
    QTest::mousePress(view, Qt::LeftButton, modifiers, at);
    for (int k = 1; k <= steps && guard; ++k) {
      const QPoint p = at + (to - at) * k / steps;
      QTest::mouseMove(view, p, 5);
    }
    if (guard) QTest::mouseRelease(view, Qt::LeftButton, modifiers, to);
  }

  void wheel(int number) {
    QWidget* view = someView();
    const QPoint at = somePoint(view);
    const int delta = below(2) == 0 ? 120 : -120;
    write(QStringLiteral("%1 wheel %2 %3 at %4,%5").arg(number).arg(nameOf(view)).arg(delta).arg(at.x()).arg(at.y()));
    QWheelEvent event(QPointF(at), QPointF(view->mapToGlobal(at)), QPoint(), QPoint(0, delta), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view, &event);
  }

  void key(int number) {
    struct Key {
      Qt::Key key;
      Qt::KeyboardModifiers modifiers;
      const char* name;
    };
    // Every shortcut but Quit (Ctrl+Q) and closing the window: the monkey stays in.
    static const Key keys[] = {
        {Qt::Key_Z, Qt::ControlModifier, "Ctrl+Z"},       {Qt::Key_Y, Qt::ControlModifier, "Ctrl+Y"},
        {Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier, "Ctrl+Shift+Z"},
        {Qt::Key_Space, Qt::NoModifier, "Space"},         {Qt::Key_Left, Qt::NoModifier, "Left"},
        {Qt::Key_Right, Qt::NoModifier, "Right"},         {Qt::Key_Up, Qt::NoModifier, "Up"},
        {Qt::Key_Down, Qt::NoModifier, "Down"},           {Qt::Key_Home, Qt::NoModifier, "Home"},
        {Qt::Key_End, Qt::NoModifier, "End"},             {Qt::Key_Delete, Qt::NoModifier, "Delete"},
        {Qt::Key_Escape, Qt::NoModifier, "Escape"},       {Qt::Key_Return, Qt::NoModifier, "Return"},
        {Qt::Key_Tab, Qt::NoModifier, "Tab"},             {Qt::Key_F, Qt::NoModifier, "F"},
        {Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier, "Ctrl+Shift+F"},
        {Qt::Key_D, Qt::ControlModifier, "Ctrl+D"},       {Qt::Key_T, Qt::ControlModifier, "Ctrl+T"},
        {Qt::Key_S, Qt::ControlModifier, "Ctrl+S"},       {Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier, "Ctrl+Shift+S"},
        {Qt::Key_O, Qt::ControlModifier, "Ctrl+O"},       {Qt::Key_N, Qt::ControlModifier, "Ctrl+N"},
        {Qt::Key_F1, Qt::NoModifier, "F1"},               {Qt::Key_1, Qt::NoModifier, "1"},
        {Qt::Key_Minus, Qt::NoModifier, "-"},             {Qt::Key_Period, Qt::NoModifier, "."},
    };
    const Key& chosen = keys[below(static_cast<int>(std::size(keys)))];
    QWidget* target = QApplication::focusWidget() != nullptr ? QApplication::focusWidget() : &window_;
    write(QStringLiteral("%1 key %2 to %3").arg(number).arg(chosen.name, nameOf(target)));
    QTest::keyClick(target, chosen.key, chosen.modifiers);
  }

  void menuAction(int number) {
    std::vector<QAction*> actions;
    std::vector<QMenu*> menus;
    for (QAction* top : window_.menuBar()->actions())
      if (top->menu() != nullptr) menus.push_back(top->menu());
    while (!menus.empty()) {
      QMenu* menu = menus.back();
      menus.pop_back();
      emit menu->aboutToShow();  // menus that fill themselves when shown (recent files)
      for (QAction* action : menu->actions()) {
        if (action->menu() != nullptr) {
          menus.push_back(action->menu());
        } else if (!action->isSeparator() && action->isEnabled() && action->shortcut() != QKeySequence::Quit &&
                   !action->text().contains(QLatin1String("Quit")) && !action->text().contains(QLatin1String("Close"))) {
          actions.push_back(action);
        }
      }
    }
    if (actions.empty()) return;
    QAction* action = actions[static_cast<std::size_t>(below(static_cast<int>(actions.size())))];
    write(QStringLiteral("%1 menu \"%2\"").arg(number).arg(action->text().remove('&')));
    action->trigger();
  }

  void spinEdit(int number) {
    std::vector<QAbstractSpinBox*> boxes;
    for (QAbstractSpinBox* box : window_.findChildren<QAbstractSpinBox*>())
      if (box->isVisible() && box->isEnabled()) boxes.push_back(box);
    if (boxes.empty()) return;
    QAbstractSpinBox* box = boxes[static_cast<std::size_t>(below(static_cast<int>(boxes.size())))];
    box->setFocus(Qt::TabFocusReason);
    QPointer<QAbstractSpinBox> guard(box);
    if (below(2) == 0) {
      const int presses = 1 + below(8);
      const bool up = below(2) == 0;
      write(QStringLiteral("%1 spin %2 %3 × %4").arg(number).arg(fieldNameOf(box), up ? "Up" : "Down").arg(presses));
      for (int k = 0; k < presses && guard; ++k) QTest::keyClick(box, up ? Qt::Key_Up : Qt::Key_Down);
      return;
    }
    static const char* texts[] = {"0", "-1", "1e9", "-1e300", "abc", "0.001", "1e-12", "", "3.5", "nan", "12345678901234567890"};
    QString text = QString::fromLatin1(texts[below(static_cast<int>(std::size(texts)))]);
    if (below(3) == 0) text = QString::number(uniform(-10.0, 10.0), 'g', 6);
    write(QStringLiteral("%1 spin %2 type \"%3\" Return").arg(number).arg(fieldNameOf(box), text));
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    if (guard) QTest::keyClicks(box, text);
    if (guard) QTest::keyClick(box, Qt::Key_Return);
  }

  void undoStorm(int number) {
    const int n = 1 + below(30);
    write(QStringLiteral("%1 undo storm: %2 × Ctrl+Z, %2 × Ctrl+Shift+Z").arg(number).arg(n));
    for (int k = 0; k < n; ++k) QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
    for (int k = 0; k < n; ++k) QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  }

  void moveDock(int number) {
    const auto docks = window_.findChildren<QDockWidget*>();
    if (docks.isEmpty()) return;
    QDockWidget* dock = docks[below(static_cast<int>(docks.size()))];
    const int pick = below(4);
    if (pick == 0) {
      write(QStringLiteral("%1 dock %2 floating %3").arg(number).arg(dock->objectName()).arg(!dock->isFloating()));
      dock->setFloating(!dock->isFloating());
    } else if (pick == 1) {
      write(QStringLiteral("%1 dock %2 shown %3").arg(number).arg(dock->objectName()).arg(!dock->isVisible()));
      dock->setVisible(!dock->isVisible());
    } else {
      static const Qt::DockWidgetArea areas[] = {Qt::LeftDockWidgetArea, Qt::RightDockWidgetArea, Qt::TopDockWidgetArea,
                                                 Qt::BottomDockWidgetArea};
      const Qt::DockWidgetArea area = areas[below(4)];
      write(QStringLiteral("%1 dock %2 to area %3").arg(number).arg(dock->objectName()).arg(static_cast<int>(area)));
      dock->setFloating(false);
      window_.addDockWidget(area, dock);
    }
  }

  void resizeWindow(int number) {
    const QSize size(320 + below(1600), 240 + below(1000));
    write(QStringLiteral("%1 resize %2x%3").arg(number).arg(size.width()).arg(size.height()));
    window_.resize(size);
  }

  void closePopups() {
    while (QWidget* popup = QApplication::activePopupWidget()) {
      write(QStringLiteral("  popup \"%1\" closed").arg(nameOf(popup)));
      popup->close();
    }
  }

  MainWindow& window_;
  std::mt19937 random_;
  std::FILE* log_;
  QTemporaryDir scratch_;
  QPointer<QFileDialog> lastAnswered_;
};

}  // namespace

int runMonkey(MainWindow& window, const MonkeyOptions& options) {
  std::FILE* log = nullptr;
  if (!options.logPath.isEmpty()) {
    log = std::fopen(QFile::encodeName(options.logPath).constData(), "w");
    if (log == nullptr) {
      std::cerr << "posturelab: --monkey: cannot write the log " << options.logPath.toStdString() << "\n";
      return 2;
    }
    std::fprintf(log, "posturelab --monkey %u --seconds %g\n", options.seed, options.seconds);
    std::fprintf(log, "limits: %d ms of the GUI thread's CPU time (busy), %d ms of wall time (blocked)\n",
                 kMonkeyHangMilliseconds * kMonkeyBuildSlowdown, kMonkeyBlockedMilliseconds * kMonkeyBuildSlowdown);
    std::fflush(log);
  }
  gPreviousHandler = qInstallMessageHandler(monkeyMessageHandler);
  auto turned = [] {
    gLastTurnCpu = cpuMilliseconds(CLOCK_THREAD_CPUTIME_ID);
    gLastTurn = nowMilliseconds();
  };
  turned();
  QTimer heartbeat;  // fires in every event loop, a dialog's own included
  QObject::connect(&heartbeat, &QTimer::timeout, turned);
  heartbeat.start(50);
  int code = 0;
  {
    Watchdog watchdog(log);
    Monkey monkey(window, options, log);
    QTimer answerer;
    QObject::connect(&answerer, &QTimer::timeout, [&monkey] { monkey.answerDialogs(); });
    answerer.start(30);
    QElapsedTimer clock;
    clock.start();
    std::mt19937 pauses(options.seed ^ 0x9e3779b9U);
    while (clock.elapsed() < static_cast<qint64>(options.seconds * 1000.0)) {
      monkey.step();
      QTest::qWait(std::uniform_int_distribution<int>(0, 25)(pauses));
      std::lock_guard<std::mutex> lock(gMessagesMutex);
      if (!gOurWarnings.isEmpty()) break;
    }
    // Let what the last events started finish, and answer what they opened.
    window.waitUntilIdle(30000);
    for (int k = 0; k < 20; ++k) QTest::qWait(30);
    answerer.stop();
  }
  heartbeat.stop();
  qInstallMessageHandler(gPreviousHandler);
  {
    std::lock_guard<std::mutex> lock(gMessagesMutex);
    for (const QString& warning : gOurWarnings) {
      std::cerr << "posturelab: --monkey: warning " << warning.toStdString() << "\n";
      if (log != nullptr) std::fprintf(log, "warning %s\n", warning.toUtf8().constData());
    }
    if (!gOurWarnings.isEmpty()) code = 1;
  }
  if (log != nullptr) {
    // The nearest the run came to a hang: what to look at on a faster build than the one that hung.
    std::fprintf(log, "longest still: %lld ms of the GUI thread's CPU time after event %d\n", gLongestBusy.load(),
                 gLongestBusyEvent.load());
    std::fprintf(log, "%s after %d events\n", code == 0 ? "nothing found" : "found", gEventNumber.load());
    std::fclose(log);
  }
  std::cerr << "posturelab: --monkey " << options.seed << ": " << gEventNumber.load() << " events, "
            << (code == 0 ? "nothing found" : "found a warning") << "\n";
  return code;
}

}  // namespace posturelab::gui
