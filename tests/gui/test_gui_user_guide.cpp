// SPDX-License-Identifier: GPL-3.0-or-later
// Help ▸ User guide with real key and mouse events: it opens on the workbench's page of docs/
// with its picture drawn as an image; a click on a picture's link shows the picture (an image,
// not its bytes as text) and Back returns to the page, Forward and Home go on; a click on a
// link to another page opens that page at the heading named; and no font warning is printed on
// the way. Then, without events: every link and picture of every page the guide holds leads to
// something it holds (the relative links of the source tree), every docs/*.md is one of its
// pages and linked from the README, and headings carry GitHub's anchors. With
// POSTURELAB_SCREENSHOT_DIR set, the guide's pages are saved there as PNGs.
#include <QtTest>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSet>
#include <QTextBlock>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QToolBar>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/user_guide_browser.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/screenshots.hpp"
#include "support/top_level_widgets.hpp"

using posturelab::gui::MainWindow;
using posturelab::gui::UserGuideBrowser;

namespace {

constexpr int kIdleWait = 60000;
/// How long a dialog may take to show [ms] (a hang guard).
constexpr int kDialogWait = 5000;

/// Every message Qt printed since the test started (qInstallMessageHandler below).
QStringList& messages() {
  static QStringList list;
  return list;
}

QtMessageHandler previousHandler = nullptr;

void recordMessage(QtMsgType type, const QMessageLogContext& context, const QString& text) {
  messages() << text;
  if (previousHandler != nullptr) previousHandler(type, context, text);
}

/// The messages about fonts: "QFont::…", "QFontDatabase: …", "Fontconfig …", and the flood of
/// "OpenType support missing for "DejaVu Sans", script 10" that text in every script brings
/// (a picture's bytes shown as text did).
QStringList fontMessages() {
  static const QRegularExpression font(QStringLiteral("font|opentype|glyph"), QRegularExpression::CaseInsensitiveOption);
  return messages().filter(font);
}

QUrl page(const char* path) { return QUrl(QStringLiteral("qrc:/") + QLatin1String(path)); }

/// What a link or a picture of `document` shown from `base` leads to.
struct Reference {
  QString name;  // as the page writes it
  QUrl target;   // resolved against the page
  bool picture;
};

QList<Reference> referencesOf(const QTextDocument* document, const QUrl& base) {
  QList<Reference> references;
  for (QTextBlock block = document->begin(); block.isValid(); block = block.next())
    for (auto it = block.begin(); !it.atEnd(); ++it) {
      const QTextCharFormat format = it.fragment().charFormat();
      if (format.isImageFormat()) {
        const QString name = format.toImageFormat().name();
        references.append({name, base.resolved(QUrl(name)), true});
      } else if (format.isAnchor() && !format.anchorHref().isEmpty()) {
        const QString name = format.anchorHref();
        references.append({name, base.resolved(QUrl(name)), false});
      }
    }
  return references;
}

/// The anchors named in `document` (headings).
QSet<QString> anchorNamesOf(const QTextDocument* document) {
  QSet<QString> names;
  for (QTextBlock block = document->begin(); block.isValid(); block = block.next())
    for (auto it = block.begin(); !it.atEnd(); ++it)
      for (const QString& name : it.fragment().charFormat().anchorNames()) names.insert(name);
  return names;
}

/// The picture drawn for `name` on the page on display, as the document holds it.
QImage pictureOf(QTextBrowser* browser, const QString& name) {
  return browser->document()->resource(QTextDocument::ImageResource, QUrl(name)).value<QImage>();
}

/// The image fragments of the page on display.
QList<QTextImageFormat> imagesOf(const QTextDocument* document) {
  QList<QTextImageFormat> images;
  for (QTextBlock block = document->begin(); block.isValid(); block = block.next())
    for (auto it = block.begin(); !it.atEnd(); ++it)
      if (it.fragment().charFormat().isImageFormat()) images << it.fragment().charFormat().toImageFormat();
  return images;
}

/// Scrolls the first link to `href` into view and clicks its middle with the mouse; false if
/// the page has no such link.
bool clickLink(QTextBrowser* browser, const QString& href) {
  for (QTextBlock block = browser->document()->begin(); block.isValid(); block = block.next())
    for (auto it = block.begin(); !it.atEnd(); ++it) {
      const QTextFragment fragment = it.fragment();
      if (fragment.charFormat().anchorHref() != href || fragment.length() < 2) continue;
      QTextCursor cursor(browser->document());
      cursor.setPosition(fragment.position() + fragment.length() / 2);
      browser->setTextCursor(cursor);
      browser->ensureCursorVisible();
      const QRect caret = browser->cursorRect(cursor);
      QTest::mouseClick(browser->viewport(), Qt::LeftButton, Qt::NoModifier, caret.center());
      return true;
    }
  return false;
}

/// The tool button of the guide's navigation action `name` ("userGuideBackAction").
QWidget* navigationButton(QDialog* guide, const char* name) {
  auto* bar = guide->findChild<QToolBar*>("userGuideNavigation");
  auto* action = guide->findChild<QAction*>(name);
  return bar != nullptr && action != nullptr ? bar->widgetForAction(action) : nullptr;
}

}  // namespace

class TestGuiUserGuide : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(settings_.install("test_gui_user_guide"));
    previousHandler = qInstallMessageHandler(recordMessage);
  }

  void cleanupTestCase() { qInstallMessageHandler(previousHandler); }

  void init() {
    window_ = posturelab::testing::startupWindow(QSize(1280, 720), kIdleWait,
                                                 posturelab::testing::Activation::Activate);
    QVERIFY(window_ != nullptr);
    messages().clear();
  }

  void cleanup() {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (qobject_cast<QDialog*>(w) != nullptr) w->close();
    window_.reset();
  }

  void opensOnTheWorkbenchPageWithItsPicture() {
    QDialog* guide = openGuide();
    QVERIFY(guide != nullptr);
    auto* browser = guide->findChild<UserGuideBrowser*>("userGuideText");
    QVERIFY(browser != nullptr);
    QCOMPARE(browser->source(), UserGuideBrowser::homePage());
    QCOMPARE(browser->source(), page("docs/workbench.md"));
    const QString text = browser->toPlainText();
    QVERIFY2(text.startsWith("The workbench"), qPrintable(text.left(80)));
    for (const char* heading : {"What the window shows", "Help and keys", "Posture space", "Properties"})
      QVERIFY2(text.contains(heading), heading);
    QVERIFY(guide->windowTitle().endsWith("The workbench"));
    // The screenshot is an image, drawn no wider than the view.
    const QImage shot = pictureOf(browser, "screenshot.png");
    QVERIFY(!shot.isNull());
    QCOMPARE(shot.size(), QImage(":/docs/screenshot.png").size());
    const QList<QTextImageFormat> images = imagesOf(browser->document());
    QCOMPARE(images.size(), 1);
    QVERIFY2(images.front().width() > 0 && images.front().width() <= browser->viewport()->width(),
             qPrintable(QString::number(images.front().width())));
    posturelab::testing::saveShot(guide, "user-guide.png");
    QVERIFY2(fontMessages().isEmpty(), qPrintable(fontMessages().join('\n')));
  }

  void aPictureLinkShowsThePictureAndBackReturns() {
    QDialog* guide = openGuide();
    QVERIFY(guide != nullptr);
    auto* browser = guide->findChild<UserGuideBrowser*>("userGuideText");
    QWidget* back = navigationButton(guide, "userGuideBackAction");
    QWidget* home = navigationButton(guide, "userGuideHomeAction");
    QVERIFY(browser != nullptr && back != nullptr && home != nullptr);
    QVERIFY(!back->isEnabled());
    QVERIFY(clickLink(browser, "small-window.png"));
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), page("docs/small-window.png"), kDialogWait);
    // The page shows the picture as an image at its own size, not its bytes as text.
    const QImage picture = pictureOf(browser, "small-window.png");
    QVERIFY(!picture.isNull());
    QCOMPARE(picture.size(), QImage(":/docs/small-window.png").size());
    QCOMPARE(imagesOf(browser->document()).size(), 1);
    const QString text = browser->toPlainText();
    QVERIFY2(!text.contains("PNG") && !text.contains("IHDR") && text.size() < 40, qPrintable(text.left(80)));
    QVERIFY(guide->windowTitle().endsWith("small-window.png"));
    posturelab::testing::saveShot(guide, "user-guide-picture.png");
    // Back (the tool button) returns to the page; Forward (Alt+Right) and Home go on.
    QVERIFY(back->isEnabled());
    QTest::mouseClick(back, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), page("docs/workbench.md"), kDialogWait);
    QVERIFY(browser->toPlainText().startsWith("The workbench"));
    QTest::keyClick(browser, Qt::Key_Right, Qt::AltModifier);
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), page("docs/small-window.png"), kDialogWait);
    QTest::mouseClick(home, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), UserGuideBrowser::homePage(), kDialogWait);
    QVERIFY2(fontMessages().isEmpty(), qPrintable(fontMessages().join('\n')));
  }

  void aPageLinkOpensThePageAtItsHeading() {
    QDialog* guide = openGuide();
    QVERIFY(guide != nullptr);
    auto* browser = guide->findChild<UserGuideBrowser*>("userGuideText");
    QVERIFY(browser != nullptr);
    QVERIFY(clickLink(browser, "stability.md#the-stability-map"));
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), page("docs/stability.md#the-stability-map"), kDialogWait);
    QVERIFY(browser->toPlainText().startsWith("Stability: stable, marginal, unstable"));
    // Scrolled to the heading: it is at the top of the view, the page's start above it.
    QVERIFY(browser->verticalScrollBar()->value() > 0);
    const QTextCursor heading = browser->document()->find("The stability map");
    QVERIFY(!heading.isNull());
    const int y = browser->cursorRect(heading).top();
    QVERIFY2(y >= 0 && y < browser->viewport()->height() / 3, qPrintable(QString::number(y)));
    QVERIFY(!pictureOf(browser, "stability-dock.png").isNull());
    posturelab::testing::saveShot(guide, "user-guide-stability.png");
    // Alt+Home is Home, Alt+Left Back (to the heading again), and Back once more the first page.
    QTest::keyClick(browser, Qt::Key_Home, Qt::AltModifier);
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), UserGuideBrowser::homePage(), kDialogWait);
    QTest::keyClick(browser, Qt::Key_Left, Qt::AltModifier);
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), page("docs/stability.md#the-stability-map"), kDialogWait);
    QTest::keyClick(browser, Qt::Key_Left, Qt::AltModifier);
    QTRY_COMPARE_WITH_TIMEOUT(browser->source(), page("docs/workbench.md"), kDialogWait);
    QVERIFY2(fontMessages().isEmpty(), qPrintable(fontMessages().join('\n')));
  }

  // Every page the guide reaches from its first page, and every link and picture on them, is in
  // the guide, and a link to a heading names one; the pages are all of docs/*.md, each linked
  // from the README.
  void everyLinkOfEveryPageIsInTheGuide() {
    UserGuideBrowser browser;
    QList<QUrl> pending = {UserGuideBrowser::homePage()};
    QSet<QString> visited;
    QSet<QString> linkedFromReadme;
    while (!pending.isEmpty()) {
      QUrl url = pending.takeFirst();
      url.setFragment(QString());
      if (visited.contains(url.path())) continue;
      visited.insert(url.path());
      browser.setSource(url);
      QCOMPARE(browser.source(), url);
      for (const Reference& reference : referencesOf(browser.document(), url)) {
        const QString where = url.path() + ": " + reference.name;
        QVERIFY2(reference.target.scheme() == "qrc", qPrintable(where + " leaves the guide"));
        QVERIFY2(UserGuideBrowser::holds(reference.target), qPrintable(where + " is not in the guide"));
        if (reference.picture) {
          QVERIFY2(!pictureOf(&browser, reference.name).isNull(), qPrintable(where + " is not a picture"));
          continue;
        }
        if (url.path() == "/README.md") linkedFromReadme.insert(reference.target.path());
        if (reference.target.path().endsWith(".md")) pending.append(reference.target);
        if (!reference.target.fragment().isEmpty()) {
          UserGuideBrowser target;
          target.setSource(reference.target);
          QVERIFY2(anchorNamesOf(target.document()).contains(reference.target.fragment()),
                   qPrintable(where + ": no such heading"));
        }
      }
    }
    QVERIFY(visited.contains("/README.md"));
    const QDir docs(QStringLiteral(POSTURELAB_SCENES_DIR "/../docs"));
    const QStringList pages = docs.entryList({"*.md"}, QDir::Files);
    QVERIFY(pages.size() >= 10);
    for (const QString& name : pages) {
      QVERIFY2(visited.contains("/docs/" + name), qPrintable(name + " is not reached in the guide"));
      QVERIFY2(linkedFromReadme.contains("/docs/" + name), qPrintable(name + " is not linked from the README"));
    }
  }

  void aLinkOutsideTheGuideSaysSo() {
    UserGuideBrowser browser;
    browser.setSource(page("docs/no-such-page.md"));
    QVERIFY(browser.toPlainText().startsWith("Not in the guide"));
    QVERIFY(browser.toPlainText().contains("/docs/no-such-page.md"));
    browser.setSource(page("LICENSE"));
    QVERIFY(browser.toPlainText().contains("GNU GENERAL PUBLIC LICENSE"));
    QVERIFY(browser.toPlainText().contains("\n"));  // kept as plain text, lines and all
  }

  void headingsHaveGitHubsAnchors() {
    QCOMPARE(UserGuideBrowser::headingAnchor("The paper's experiment in three commands"),
             QString("the-papers-experiment-in-three-commands"));
    QCOMPARE(UserGuideBrowser::headingAnchor("Set up (Debian 12, as root, from this folder)"),
             QString("set-up-debian-12-as-root-from-this-folder"));
    QCOMPARE(UserGuideBrowser::headingAnchor("1. The model"), QString("1-the-model"));
    QCOMPARE(UserGuideBrowser::headingAnchor("Stability: stable, marginal, unstable"),
             QString("stability-stable-marginal-unstable"));
  }

 private:
  /// Opens Help ▸ User guide with the keyboard (Alt+H, then U) and returns its dialog.
  QDialog* openGuide() {
    auto* help = window_->menuBar()->findChild<QMenu*>("helpMenu");
    if (help == nullptr) return nullptr;
    QTest::keyClick(window_.get(), Qt::Key_H, Qt::AltModifier);
    if (!QTest::qWaitFor([help] { return help->isVisible(); }, kDialogWait)) return nullptr;
    QTest::keyClick(help, Qt::Key_U);
    return posturelab::testing::waitForTopLevel<QDialog>("userGuideDialog", kDialogWait);
  }

  posturelab::testing::IsolatedSettings settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestGuiUserGuide)
#include "test_gui_user_guide.moc"
