// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The document's files: New, Open (dialog, recent files, dropped files), Save, Save As
/// (atomic), the question about unsaved changes, and the window title "name[*] — PostureLab".
/// Failures leave the scene (or the file on disk) as it was and say why in a message box and
/// on the status bar.

#include <QObject>
#include <QString>

#include "posturelab/io/scene_file.hpp"
#include "posturelab/model/scene.hpp"

class QAction;
class QMainWindow;
class QMenu;

namespace posturelab::gui {

class SceneDocument;

/// File actions of the workbench over one SceneDocument.
class SceneFileController : public QObject {
  Q_OBJECT
 public:
  /// Most recent files remembered.
  static constexpr int kMaxRecentFiles = 8;

  /// `window` parents the dialogs, shows the title and accepts dropped scene files (a local
  /// file dropped on it is opened after the question about unsaved changes).
  SceneFileController(SceneDocument* document, QMainWindow* window);

  QAction* newAction() const { return new_; }
  QAction* openAction() const { return open_; }
  QAction* saveAction() const { return save_; }
  QAction* saveAsAction() const { return saveAs_; }
  /// Fills `menu` with the recent files each time it is about to show.
  void attachRecentMenu(QMenu* menu);

  /// Shows `file` (a scene, with the unknown keys of its file) as an unmodified document from
  /// `filePath` (empty: untitled).
  void setScene(const SceneFile& file, const QString& filePath);
  /// Loads a scene file; on failure the scene stays, a message box and the status bar say why.
  bool openFile(const QString& path);
  /// Writes the scene atomically to `path` and makes it the document's file.
  bool saveFileAs(const QString& path);
  /// Save to the current file (asks for a name when there is none).
  bool save();
  /// True when it is fine to discard the scene (saved, discarded, or nothing to lose).
  bool maybeSave();

 protected:
  /// The window's drag-enter and drop events: a local file is accepted and opened.
  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  /// A one-line message for the status bar.
  void message(const QString& text);

 private:
  void newScene();
  void openWithDialog();
  bool saveAsWithDialog();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu(QMenu* menu);
  void updateTitle();
  void showLoadError(const QString& message);

  SceneDocument* document_;
  QMainWindow* window_;
  QAction* new_;
  QAction* open_;
  QAction* save_;
  QAction* saveAs_;
};

}  // namespace posturelab::gui
