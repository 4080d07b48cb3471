// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The workbench's Help menu: User guide (the pages of docs/ with their pictures, built into the
/// resources, with Back, Forward and Home: app/gui/user_guide_browser.hpp), Keyboard shortcuts (F1: every action's keys, read from the window's actions, and
/// the views' mouse and key gestures), About PostureLab (version, license, the method's paper,
/// the libraries and their versions) and About Qt.

#include <QList>
#include <QObject>
#include <QPair>
#include <QString>

class QAction;
class QDialog;
class QMainWindow;
class QMenu;

namespace posturelab::gui {

/// Adds Help to `window`'s menu bar; the dialogs open non-modal, one of each at a time.
class HelpMenu : public QObject {
  Q_OBJECT
 public:
  explicit HelpMenu(QMainWindow* window);

  QMenu* menu() const { return menu_; }
  QAction* userGuideAction() const { return userGuideAction_; }
  QAction* shortcutsAction() const { return shortcutsAction_; }
  QAction* aboutAction() const { return aboutAction_; }
  QAction* aboutQtAction() const { return aboutQtAction_; }

  /// (what, keys) for every action of `window` that has a shortcut, in menu text without '&',
  /// then the gestures of the views; keys in the platform's notation ("Ctrl+Shift+Z, Ctrl+Y").
  static QList<QPair<QString, QString>> shortcutRows(const QMainWindow* window);
  /// The About text (rich text).
  static QString aboutText();
  /// The method's paper as PostureLab cites it (plain text), the same words as in the README and
  /// both man pages: the title, and that the project's copy of the paper gives nothing more.
  static QString paperCitation();

 public slots:
  void showUserGuide();
  void showShortcuts();
  void showAbout();

 private:
  /// Raises `dialog` if it is open, else makes it with `make` and shows it.
  template <class Make>
  void showOnce(QDialog*& dialog, Make make);

  QMainWindow* window_;
  QMenu* menu_ = nullptr;
  QAction* userGuideAction_ = nullptr;
  QAction* shortcutsAction_ = nullptr;
  QAction* aboutAction_ = nullptr;
  QAction* aboutQtAction_ = nullptr;
  QDialog* userGuide_ = nullptr;
  QDialog* shortcuts_ = nullptr;
  QDialog* about_ = nullptr;
};

}  // namespace posturelab::gui
