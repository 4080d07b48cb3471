// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The text browser of Help ▸ User guide: the documentation of the source tree (README.md,
/// LICENSE, docs/*.md and docs/*.png), built into the resources under the paths it has there
/// (`qrc:/docs/workbench.md`, `qrc:/README.md`; cmake/UserGuideResources.cmake), shown page by
/// page with the browser's history:
/// - a Markdown page is shown as Markdown; its headings carry the anchors GitHub gives them
///   ("## The stability map" is `#the-stability-map`), so `stability.md#the-stability-map`
///   opens that page at that heading;
/// - pictures are loaded as images and drawn no wider than the view, shrunk smoothly; a link
///   to a picture opens a page that shows it, and Back returns;
/// - a link to something the guide does not hold opens a page that says so;
/// - links with a scheme of their own (https:, mailto:) are handed to the desktop.

#include <QTextBrowser>
#include <QUrl>

namespace posturelab::gui {

class UserGuideBrowser : public QTextBrowser {
  Q_OBJECT
 public:
  explicit UserGuideBrowser(QWidget* parent = nullptr);

  /// The page the guide opens on (and Home goes to): the workbench's page.
  static QUrl homePage();
  /// Whether `url` (absolute, qrc:) names something the guide holds.
  static bool holds(const QUrl& url);
  /// The anchor GitHub gives a heading: lower case, letters, digits, '-' and '_' kept, spaces
  /// to '-', everything else dropped ("The paper's experiment" → "the-papers-experiment").
  static QString headingAnchor(const QString& heading);
  /// The title of the page on display: its first heading, or the picture's file name.
  QString pageTitle() const;

  QVariant loadResource(int type, const QUrl& name) override;

 protected:
  void doSetSource(const QUrl& name, QTextDocument::ResourceType type) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// Gives every heading of the page its anchor name.
  void nameHeadings();
  /// Shows each picture at its own size, or a smoothly shrunk copy as wide as the view.
  void fitImages();
};

}  // namespace posturelab::gui
