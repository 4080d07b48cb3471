// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Autosave of the workbench's document: every `autosave/intervalSeconds` (QSettings, default
/// 10 s; 0 turns it off) a modified document that changed since its last autosave is written
/// to the autosave folder (app/gui/document/autosave_store.hpp); the files go when the document
/// becomes clean (saved, reverted by undo, replaced by New or Open) and at the session's clean
/// end. A workbench that is killed leaves them for the next start to offer
/// (app/gui/document/autosave_recovery.hpp).

#include <QObject>
#include <QTimer>

#include "app/gui/document/autosave_store.hpp"

namespace posturelab::gui {

class SceneDocument;

/// Default autosave interval [s].
inline constexpr int kDefaultAutosaveSeconds = 10;

/// Watches one SceneDocument and autosaves it.
class Autosaver : public QObject {
  Q_OBJECT
 public:
  /// A new session (a fresh id) in autosaveFolder(); the interval is read from the settings.
  explicit Autosaver(SceneDocument* document, QObject* parent = nullptr);
  /// Ends the session cleanly (endSession()).
  ~Autosaver() override;

  /// Writes the document now if it is modified (the timer's work); false when a write failed.
  bool saveNow();
  /// Removes this session's files and lock: the workbench closes cleanly.
  void endSession();
  /// This session's files.
  const AutosaveStore& store() const { return store_; }
  /// The interval in use [s] (0: off).
  int intervalSeconds() const { return intervalSeconds_; }

 signals:
  /// A one-line message for the status bar (a failed autosave).
  void message(const QString& text);

 private:
  SceneDocument* document_;
  AutosaveStore store_;
  QTimer timer_;
  int intervalSeconds_ = kDefaultAutosaveSeconds;
  bool changed_ = false;  ///< edited since the last autosave
  bool written_ = false;  ///< this session's files exist
  bool ended_ = false;
};

}  // namespace posturelab::gui
