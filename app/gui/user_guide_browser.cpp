// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/user_guide_browser.hpp"

#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QImage>
#include <QList>
#include <QResizeEvent>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>

#include <algorithm>

#include "app/gui/resources.hpp"

namespace posturelab::gui {
namespace {

/// How the guide shows a file, by its suffix.
enum class PageKind { Markdown, Html, Picture, PlainText };

PageKind kindOf(const QUrl& url) {
  const QString suffix = QFileInfo(url.path()).suffix().toLower();
  if (suffix == QLatin1String("md")) return PageKind::Markdown;
  if (suffix == QLatin1String("html") || suffix == QLatin1String("htm")) return PageKind::Html;
  if (suffix == QLatin1String("png") || suffix == QLatin1String("jpg") || suffix == QLatin1String("jpeg") ||
      suffix == QLatin1String("svg") || suffix == QLatin1String("gif"))
    return PageKind::Picture;
  return PageKind::PlainText;
}

/// The image format property that keeps the name a picture was loaded by, when the image
/// shows a shrunk copy of it (fitImages).
constexpr int kLoadedName = QTextFormat::UserProperty + 1;

/// The file of the resources behind a qrc: URL.
QString resourceFile(const QUrl& url) { return QLatin1Char(':') + url.path(); }

/// A page that shows one picture, with its file name under it.
QString picturePage(const QUrl& url) {
  const QString name = QFileInfo(url.path()).fileName().toHtmlEscaped();
  return QStringLiteral("<html><head><title>%1</title></head><body><p><img src=\"%1\"></p>"
                        "<p>%1</p></body></html>")
      .arg(name);
}

/// The page of a link to something the guide does not hold, in the form asked for.
QString missingPage(const QUrl& url, int type) {
  const QString path = url.path();
  if (type == QTextDocument::MarkdownResource)
    return QObject::tr("# Not in the guide\n\n`%1` is not part of the user guide built into the "
                       "program.\n")
        .arg(path);
  return QObject::tr("<html><head><title>Not in the guide</title></head><body><h1>Not in the guide</h1>"
                     "<p><code>%1</code> is not part of the user guide built into the program.</p>"
                     "</body></html>")
      .arg(path.toHtmlEscaped());
}

}  // namespace

UserGuideBrowser::UserGuideBrowser(QWidget* parent) : QTextBrowser(parent) {
  ensureResources();
  setOpenExternalLinks(true);  // https:, mailto: go to the desktop; qrc: pages open here
  setSource(homePage());
}

QUrl UserGuideBrowser::homePage() { return QUrl(QStringLiteral("qrc:/docs/workbench.md")); }

bool UserGuideBrowser::holds(const QUrl& url) {
  return url.scheme() == QLatin1String("qrc") && QFileInfo(resourceFile(url)).isFile();
}

QString UserGuideBrowser::headingAnchor(const QString& heading) {
  QString anchor;
  for (const QChar c : heading.trimmed()) {
    if (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_'))
      anchor += c.toLower();
    else if (c.isSpace())
      anchor += QLatin1Char('-');
  }
  return anchor;
}

QString UserGuideBrowser::pageTitle() const {
  if (kindOf(source()) == PageKind::Picture) return QFileInfo(source().path()).fileName();
  for (QTextBlock block = document()->begin(); block.isValid(); block = block.next())
    if (block.blockFormat().headingLevel() > 0) return block.text();
  return documentTitle();
}

QVariant UserGuideBrowser::loadResource(int type, const QUrl& name) {
  const QUrl url = name.isRelative() ? source().resolved(name) : name;
  if (url.scheme() != QLatin1String("qrc")) return QTextBrowser::loadResource(type, name);
  if (type == QTextDocument::ImageResource) {
    const QImage picture(resourceFile(url));
    return picture.isNull() ? QVariant() : QVariant(picture);
  }
  if (type != QTextDocument::HtmlResource && type != QTextDocument::MarkdownResource)
    return QTextBrowser::loadResource(type, name);
  if (!holds(url)) return missingPage(url, type);
  const PageKind kind = kindOf(url);
  if (kind == PageKind::Picture) return picturePage(url);
  QFile file(resourceFile(url));
  if (!file.open(QIODevice::ReadOnly)) return missingPage(url, type);
  const QString text = QString::fromUtf8(file.readAll());
  if (kind == PageKind::PlainText) return QStringLiteral("<pre>%1</pre>").arg(text.toHtmlEscaped());
  return text;
}

void UserGuideBrowser::doSetSource(const QUrl& name, QTextDocument::ResourceType type) {
  QTextBrowser::doSetSource(name, type);
  nameHeadings();
  fitImages();
  // The headings have their anchors only now: scroll to the one asked for again.
  if (!name.fragment().isEmpty()) scrollToAnchor(name.fragment());
}

void UserGuideBrowser::resizeEvent(QResizeEvent* event) {
  QTextBrowser::resizeEvent(event);
  fitImages();
}

void UserGuideBrowser::nameHeadings() {
  if (kindOf(source()) != PageKind::Markdown) return;
  QHash<QString, int> seen;  // a repeated heading's anchor gets "-1", "-2", … as on GitHub
  for (QTextBlock block = document()->begin(); block.isValid(); block = block.next()) {
    if (block.blockFormat().headingLevel() == 0 || block.length() <= 1) continue;
    QString anchor = headingAnchor(block.text());
    const int repeats = seen.value(anchor, 0);
    seen.insert(anchor, repeats + 1);
    if (repeats > 0) anchor += QStringLiteral("-%1").arg(repeats);
    QTextCursor cursor(block);
    cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
    QTextCharFormat format;
    format.setAnchor(true);
    format.setAnchorNames({anchor});
    cursor.mergeCharFormat(format);
  }
}

void UserGuideBrowser::fitImages() {
  // Every picture is drawn at most as wide as the view, keeping its aspect ratio. Qt's text
  // layout would shrink a wide picture itself but draws it without filtering (the screenshots'
  // text breaks up), so the shrunk copy is made here, smoothly, once per width, and the image
  // refers to it; the picture as loaded stays the resource of its own name.
  const qreal ratio = devicePixelRatioF();
  const int available = std::max(
      64, viewport()->width() - static_cast<int>(2.0 * document()->documentMargin()) - 2);
  struct Placed {
    int position;
    int length;
    QTextImageFormat format;
  };
  QList<Placed> images;
  for (QTextBlock block = document()->begin(); block.isValid(); block = block.next())
    for (auto it = block.begin(); !it.atEnd(); ++it) {
      const QTextFragment fragment = it.fragment();
      const QTextImageFormat format = fragment.charFormat().toImageFormat();
      if (format.isValid()) images.append({fragment.position(), fragment.length(), format});
    }
  for (Placed& image : images) {
    if (!image.format.hasProperty(kLoadedName)) image.format.setProperty(kLoadedName, image.format.name());
    const QString loaded = image.format.stringProperty(kLoadedName);
    const QImage picture = document()->resource(QTextDocument::ImageResource, QUrl(loaded)).value<QImage>();
    if (picture.isNull()) continue;
    const int width = std::min(picture.width(), available);
    QString name = loaded;
    if (width < picture.width()) {
      name = QStringLiteral("%1#width=%2").arg(loaded).arg(width);
      if (name == image.format.name()) continue;
      QImage shrunk = picture.scaledToWidth(static_cast<int>(width * ratio), Qt::SmoothTransformation);
      shrunk.setDevicePixelRatio(ratio);
      document()->addResource(QTextDocument::ImageResource, QUrl(name), shrunk);
    } else if (name == image.format.name()) {
      continue;
    }
    image.format.setName(name);
    image.format.setWidth(width);
    image.format.setHeight(static_cast<qreal>(width) * picture.height() / picture.width());
    QTextCursor cursor(document());
    cursor.setPosition(image.position);
    cursor.setPosition(image.position + image.length, QTextCursor::KeepAnchor);
    cursor.setCharFormat(image.format);
  }
}

}  // namespace posturelab::gui
