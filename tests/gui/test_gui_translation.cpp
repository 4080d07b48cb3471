// SPDX-License-Identifier: GPL-3.0-or-later
// The workbench in German: the translator installed as main() installs it (installTranslations),
// then the main window's menus, toolbars, docks, properties, plots and status bar, the dialogs
// its menus open (clicked with the mouse) and an error box. Every text shown in German that is
// also shown, identically, by the same window in English is still English and fails the test,
// unless it is made only of units, symbols and proper names (kSameInGerman). The failure lists
// each such text with the widget that shows it and what to do: translate it in
// translations/posturelab_de.ts (its context is named) or wrap it in tr() first. The .ts itself
// has no unfinished message either (after `cmake --build build --target posturelab_lupdate`
// the new strings of the sources are listed here until they are translated).
#include <QtTest>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <qcustomplot.h>

#include <map>
#include <memory>
#include <set>
#include <vector>

#include "app/gui/command_line.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/resources.hpp"
#include "app/gui/translations.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"

using namespace posturelab::gui;

namespace {

constexpr int kIdleWait = 60000;
/// How long a menu or dialog may take to appear [ms]: a hang guard, not a timing limit.
constexpr int kShowWait = 10000;

const QString kTsFile = QStringLiteral(POSTURELAB_SCENES_DIR "/../translations/posturelab_de.ts");

/// Words that are the same in German (units, symbols, proper names, file formats, and the few
/// German words spelled as in English). A text made only of these, numbers and punctuation is
/// not reported when it is shown unchanged.
const std::set<QString> kSameInGerman = {
    // units and symbols
    "rad", "px", "dpi", "fps", "kg", "min", "ms", "Hz", "ff", "in",
    // proper names, programs, formats
    "PostureLab", "Qt", "QCustomPlot", "Eigen", "Boost", "Box", "OMPL", "MuJoCo", "MJCF", "URDF", "PNG", "SVG",
    "PDF", "GIF", "CSV", "HTML", "JSON", "plab", "json", "xml", "urdf", "csv", "html", "svg", "png", "gif",
    "mp", "webm", "VP", "Runge", "Kutta", "GPL", "posturelab", "cli",
    // keys as Qt names them in German too
    "Esc", "Ctrl", "Shift", "Alt", "Del",
    // German words spelled as in English
    "Simulation", "Integrator", "Name", "Radius", "Arm", "Pause", "Details", "Format", "Videos", "Computed",
    "Torque", "nominal", "Start", "Linear", "Animation", "Video",
};

struct ShownText {
  QString text;   ///< as shown, accelerator ampersands removed
  QString where;  ///< the widget chain that shows it
};

QString plain(QString text) {
  text.replace(QRegularExpression(QStringLiteral("&(?!&)")), QString());
  return text.trimmed();
}

QString chainOf(const QObject* o) {
  QStringList chain;
  for (int depth = 0; o != nullptr && depth < 4; o = o->parent(), ++depth)
    chain << QStringLiteral("%1(%2)").arg(QString::fromLatin1(o->metaObject()->className()), o->objectName());
  return chain.join(QStringLiteral(" < "));
}

/// What the scene file says (its name, its obstacles' names): the user's words, not the window's.
QStringList sceneWords() {
  QStringList words;
  const auto scene = loadStartupScene(QString());
  if (!scene.ok()) return words;
  words << QString::fromStdString(scene->scene.name);
  for (const auto& obstacle : scene->scene.obstacles) words << QString::fromStdString(obstacle.name);
  words.removeAll(QString());
  return words;
}

/// Whether `text` is made only of the scene's own words, words spelled the same in both
/// languages (kSameInGerman), one- and two-letter symbols (x, n, dt, Kp, τ), numbers and punctuation.
bool sameInEveryLanguage(QString text) {
  static const QStringList data = sceneWords();
  for (const QString& d : data) text.remove(d);
  static const QRegularExpression word(QStringLiteral("\\p{L}+"));
  for (auto it = word.globalMatch(text); it.hasNext();) {
    const QString w = it.next().captured();
    if (w.size() <= 2 || kSameInGerman.count(w) > 0) continue;
    return false;
  }
  return true;
}

/// Collects the user-visible texts of widgets and actions.
class TextCollector {
 public:
  std::vector<ShownText> texts;

  void add(const QString& text, const QObject* owner, const char* what) {
    const QString shown = plain(text);
    if (shown.isEmpty()) return;
    texts.push_back({shown, QStringLiteral("%1 of %2").arg(QLatin1String(what), chainOf(owner))});
  }

  void addAction(const QAction* a) {
    if (a->isSeparator()) return;
    add(a->text(), a, "text");
    if (plain(a->toolTip()) != plain(a->text())) add(a->toolTip(), a, "tooltip");
    add(a->statusTip(), a, "status tip");
    add(plain(a->iconText()) != plain(a->text()) ? a->iconText() : QString(), a, "icon text");
  }

  void addPlot(QCustomPlot* plot) {
    for (QCPAxisRect* rect : plot->axisRects())
      for (QCPAxis* axis : rect->axes()) add(axis->label(), plot, "axis label");
    for (int i = 0; i < plot->plottableCount(); ++i) add(plot->plottable(i)->name(), plot, "plot legend");
    for (int i = 0; i < plot->itemCount(); ++i)
      if (auto* item = qobject_cast<QCPItemText*>(plot->item(i)); item != nullptr && item->visible()) add(item->text(), plot, "plot text");
    for (int i = 0; i < plot->plotLayout()->elementCount(); ++i)
      if (auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->elementAt(i))) add(title->text(), plot, "plot title");
  }

  /// `root` and everything below it, hidden widgets too (the obstacle and waypoint groups).
  void addTree(QWidget* root) {
    QList<QWidget*> widgets = root->findChildren<QWidget*>();
    widgets.prepend(root);
    for (QWidget* w : widgets) {
      if (w->isWindow() || qobject_cast<QDockWidget*>(w) != nullptr) add(w->windowTitle(), w, "title");
      add(w->toolTip(), w, "tooltip");
      add(w->statusTip(), w, "status tip");
      add(w->accessibleName(), w, "accessible name");
      add(w->accessibleDescription(), w, "accessible description");
      for (const QAction* a : w->actions()) addAction(a);
      if (auto* label = qobject_cast<QLabel*>(w)) add(label->text(), w, "label");
      if (auto* button = qobject_cast<QAbstractButton*>(w)) add(button->text(), w, "button");
      if (auto* group = qobject_cast<QGroupBox*>(w)) add(group->title(), w, "group box");
      if (auto* edit = qobject_cast<QLineEdit*>(w)) add(edit->placeholderText(), w, "placeholder");
      if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) add(spin->specialValueText(), w, "special value");
      if (auto* spin = qobject_cast<QSpinBox*>(w)) {
        add(spin->suffix(), w, "suffix");
        add(spin->prefix(), w, "prefix");
      }
      if (auto* spin = qobject_cast<QDoubleSpinBox*>(w)) {
        add(spin->suffix(), w, "suffix");
        add(spin->prefix(), w, "prefix");
      }
      // a file dialog's folders, files and dates are the disk's, not the window's words
      const bool files = qobject_cast<QFileDialog*>(w->window()) != nullptr;
      if (auto* box = qobject_cast<QComboBox*>(w); box != nullptr && !files)
        for (int i = 0; i < box->count(); ++i) add(box->itemText(i), w, "combo item");
      if (auto* tabs = qobject_cast<QTabBar*>(w))
        for (int i = 0; i < tabs->count(); ++i) {
          add(tabs->tabText(i), w, "tab");
          add(tabs->tabToolTip(i), w, "tab tooltip");
        }
      if (auto* bar = qobject_cast<QStatusBar*>(w)) add(bar->currentMessage(), w, "status message");
      if (auto* plot = qobject_cast<QCustomPlot*>(w)) addPlot(plot);
      if (auto* view = qobject_cast<QAbstractItemView*>(w); view != nullptr && view->model() != nullptr && !files) {
        const QAbstractItemModel* model = view->model();
        for (int c = 0; c < model->columnCount(); ++c) add(model->headerData(c, Qt::Horizontal).toString(), w, "column header");
        for (int r = 0; r < std::min(model->rowCount(), 200); ++r)
          for (int c = 0; c < model->columnCount(); ++c) add(model->index(r, c).data().toString(), w, "table cell");
      }
    }
  }
};

/// The visible top-level windows but `except` and menus.
QList<QWidget*> openWindows(const QWidget* except) {
  QList<QWidget*> open;
  for (QWidget* w : QApplication::topLevelWidgets())
    if (w != except && w->isVisible() && qobject_cast<QMenu*>(w) == nullptr) open << w;
  return open;
}

/// What a run of the workbench shows: the window with its menus opened by mouse clicks, then
/// each dialog its Export and Help menus open (and an error box), each closed again.
class WindowWalk {
 public:
  TextCollector collected;
  QStringList problems;  ///< steps that did not work (a menu that did not open, …)

  void walk(MainWindow& window) {
    QMenuBar* bar = window.menuBar();
    // Open every menu of the menu bar with a click: what is shown, and the menu works.
    for (QAction* top : bar->actions()) {
      if (top->menu() == nullptr) continue;
      QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(top).center());
      if (!QTest::qWaitFor([&] { return top->menu()->isVisible(); }, kShowWait)) problems << "menu did not open: " + top->text();
      collected.addTree(top->menu());
      for (QAction* a : top->menu()->actions())
        if (a->menu() != nullptr) collected.addTree(a->menu());
      top->menu()->close();
    }
    collected.addTree(&window);
    // Every dialog of File ▸ Export and of Help (but Qt's own About Qt).
    for (QAction* top : bar->actions()) {
      if (top->menu() == nullptr) continue;
      for (QAction* a : top->menu()->actions()) {
        if (a->menu() != nullptr && a->menu()->objectName() == QLatin1String("exportMenu"))
          for (QAction* entry : a->menu()->actions()) openDialog(window, {top, a, entry});
        if (a->objectName() == QLatin1String("userGuideAction") || a->objectName() == QLatin1String("shortcutsAction") ||
            a->objectName() == QLatin1String("aboutAction"))
          openDialog(window, {top, a});
      }
    }
    // An error box: a scene file that is not JSON.
    QTemporaryDir folder;
    const QString bad = folder.filePath(QStringLiteral("bad.plab.json"));
    QFile file(bad);
    if (file.open(QIODevice::WriteOnly)) file.write("not a scene");
    file.close();
    if (window.openFile(bad)) problems << "a file that is not JSON was opened";
    collectNewWindows(window, "the load error box");
  }

 private:
  /// Clicks through `path` (a menu of the menu bar, its submenus, the action) with the mouse.
  void openDialog(MainWindow& window, const QList<QAction*>& path) {
    const QAction* last = path.back();
    if (last->isSeparator() || last->menu() != nullptr) return;
    if (!last->isEnabled()) {
      problems << "disabled, its dialog not checked: " + plain(last->text());
      return;
    }
    QMenuBar* bar = window.menuBar();
    QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(path[0]).center());
    QMenu* menu = path[0]->menu();
    for (qsizetype i = 1; i < path.size(); ++i) {
      if (!QTest::qWaitFor([&] { return menu->isVisible(); }, kShowWait)) {
        problems << "menu did not open: " + plain(menu->title());
        return;
      }
      QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier, menu->actionGeometry(path[i]).center());
      if (path[i]->menu() != nullptr) menu = path[i]->menu();
    }
    collectNewWindows(window, plain(last->text()));
  }

  /// Waits for a window opened by the last step, collects the texts of every such window and
  /// closes them.
  void collectNewWindows(MainWindow& window, const QString& opener) {
    if (!QTest::qWaitFor([&] { return !openWindows(&window).isEmpty(); }, kShowWait)) {
      problems << "no window opened: " + opener;
      return;
    }
    QTest::qWait(50);  // a dialog fills its fields once shown
    for (QWidget* w : openWindows(&window)) {
      collected.addTree(w);
      if (auto* dialog = qobject_cast<QDialog*>(w)) dialog->reject();
      else w->close();
    }
    QVERIFY(QTest::qWaitFor([&] { return openWindows(&window).isEmpty(); }, kShowWait));
  }
};

/// The walk of a fresh window on the startup scene, in whatever language is installed.
std::unique_ptr<WindowWalk> walkStartupWindow() {
  auto window = posturelab::testing::startupWindow(QSize(1280, 800), kIdleWait,
                                                   posturelab::testing::Activation::Activate);
  if (!window) return nullptr;
  auto walk = std::make_unique<WindowWalk>();
  walk->walk(*window);
  return walk;
}

/// One message of a .ts file.
struct TsMessage {
  QString context;
  QString source;
  bool finished = false;
};

/// The messages of `path` but the vanished and obsolete ones; empty with `error` set when the file cannot be read.
std::vector<TsMessage> readTs(const QString& path, QString& error) {
  std::vector<TsMessage> messages;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    error = path + ": " + file.errorString();
    return messages;
  }
  QXmlStreamReader xml(&file);
  QString context;
  TsMessage message;
  bool gone = false;
  while (xml.readNext() != QXmlStreamReader::EndDocument && !xml.hasError()) {
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("context")) {
      context.clear();
    } else if (xml.name() == QLatin1String("name")) {
      context = xml.readElementText();
    } else if (xml.name() == QLatin1String("message")) {
      message = TsMessage{context, {}, false};
      gone = false;
    } else if (xml.name() == QLatin1String("source")) {
      message.source = xml.readElementText();
    } else if (xml.name() == QLatin1String("translation")) {
      const QString type = xml.attributes().value(QLatin1String("type")).toString();
      gone = type == QLatin1String("vanished") || type == QLatin1String("obsolete");
      message.finished = type.isEmpty();
      const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
      if (text.trimmed().isEmpty()) message.finished = false;
      if (!gone) messages.push_back(message);
    }
  }
  if (xml.hasError()) error = path + ": " + xml.errorString();
  return messages;
}

}  // namespace

class TestGuiTranslation : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(settings_.install("test_gui_translation")); }

  void everyMessageOfTheTsFileIsTranslated() {
    QString error;
    const std::vector<TsMessage> messages = readTs(kTsFile, error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY2(messages.size() >= 500, qPrintable(QString::number(messages.size())));
    QStringList unfinished;
    for (const TsMessage& m : messages)
      if (!m.finished) unfinished << QStringLiteral("  [%1] \"%2\"").arg(m.context, m.source);
    for (const QString& line : unfinished) qWarning().noquote() << "untranslated:" << line;  // QVERIFY2 cuts long lists
    QVERIFY2(unfinished.isEmpty(),
             qPrintable(QStringLiteral("%1 untranslated message(s) in %2 (translate them in Qt Linguist or the "
                                       "file itself):\n%3")
                            .arg(unfinished.size())
                            .arg(kTsFile, unfinished.join('\n'))));
  }

  void germanIsChosenForGermanLocales() {
    // Only what installTranslations would find (it installs them for good, last, in
    // everyTextOfTheWindowIsGerman): any German locale finds posturelab_de, English none.
    ensureResources();
    QTranslator probe;
    QVERIFY(probe.load(QLocale(QLocale::German, QLocale::Austria), "posturelab", "_", ":/i18n"));
    QCOMPARE(probe.translate("posturelab::gui::MainWindow", "&File"), QStringLiteral("&Datei"));
    QTranslator english;
    QVERIFY(!english.load(QLocale(QLocale::English, QLocale::UnitedStates), "posturelab", "_", ":/i18n"));
  }

  void everyTextOfTheWindowIsGerman() {
    // The same window in English first: its texts are the sources.
    const auto english = walkStartupWindow();
    QVERIFY(english != nullptr);
    std::set<QString> englishTexts;
    for (const ShownText& t : english->collected.texts) englishTexts.insert(t.text);
    QVERIFY2(englishTexts.count(QStringLiteral("File")) == 1, "the English window has no File menu");

    // German, installed as main() installs it.
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    const InstalledTranslations installed = installTranslations(*qApp, QLocale(QLocale::German, QLocale::Germany));
    QVERIFY2(installed.posturelab, "no posturelab_de.qm in the resources (:/i18n)");
    QVERIFY2(installed.qt, "no qtbase_de.qm in Qt's translations folder (Debian: qt6-translations-l10n)");
    QCOMPARE(installed.language, QStringLiteral("de_DE"));
    const auto german = walkStartupWindow();
    QVERIFY(german != nullptr);
    QVERIFY2(german->problems.isEmpty(), qPrintable(german->problems.join('\n')));

    // Where each source text lives in the .ts, to name it in the failure.
    QString error;
    std::map<QString, TsMessage> ts;
    for (const TsMessage& m : readTs(kTsFile, error)) ts.emplace(plain(m.source), m);
    QVERIFY2(error.isEmpty(), qPrintable(error));

    std::set<QString> reported;
    QStringList stillEnglish;
    int checked = 0;
    for (const ShownText& t : german->collected.texts) {
      ++checked;
      if (englishTexts.count(t.text) == 0 || sameInEveryLanguage(t.text)) continue;
      if (!reported.insert(t.text + t.where).second) continue;
      const auto found = ts.find(t.text);
      const QString fix = found == ts.end() ? QStringLiteral("not in posturelab_de.ts: wrap it in tr() and run posturelab_lupdate")
                          : found->second.finished
                              ? QStringLiteral("[%1] translated as itself: translate it, or add its words to kSameInGerman").arg(found->second.context)
                              : QStringLiteral("[%1] untranslated in posturelab_de.ts").arg(found->second.context);
      stillEnglish << QStringLiteral("  \"%1\" — %2 — %3").arg(t.text, t.where, fix);
    }
    for (const QString& line : stillEnglish) qWarning().noquote() << "still English:" << line;  // QVERIFY2 cuts long lists
    QVERIFY2(checked >= 400, qPrintable(QString::number(checked)));
    QVERIFY2(stillEnglish.isEmpty(), qPrintable(QStringLiteral("%1 text(s) still in English in the German window:\n%2")
                                                    .arg(stillEnglish.size())
                                                    .arg(stillEnglish.join('\n'))));

    // Qt's own texts are German too (qtbase_de.qm): a dialog's standard button.
    QDialogButtonBox buttons(QDialogButtonBox::Cancel);
    QCOMPARE(plain(buttons.button(QDialogButtonBox::Cancel)->text()), QStringLiteral("Abbrechen"));
  }

 private:
  posturelab::testing::IsolatedSettings settings_;
};

QTEST_MAIN(TestGuiTranslation)
#include "test_gui_translation.moc"
