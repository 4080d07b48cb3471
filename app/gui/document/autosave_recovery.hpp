// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The question at start when autosaves of sessions that did not end cleanly are in the
/// autosave folder (app/gui/document/autosave_store.hpp): Recover opens the newest as a
/// modified document (title marked "(recovered)", undo history starting there) and removes
/// its old session's files; Discard removes them all; Later keeps them for the next start.
/// The others of several are kept (offered again next time). A window-modal box (open(),
/// never exec()), so that nothing waits on it; scripted modes (--screenshot, --measure-drag,
/// --monkey) do not ask.

#include <QObject>

#include <vector>

#include "app/gui/document/autosave_store.hpp"

class QMessageBox;

namespace posturelab::gui {

class MainWindow;

/// What the user chose.
enum class RecoveryChoice { Recover, Discard, Later };

/// The offer over one window.
class AutosaveRecovery : public QObject {
  Q_OBJECT
 public:
  explicit AutosaveRecovery(MainWindow* window);

  /// Claims the orphaned autosaves in `folder` (default: autosaveFolder()); when there are,
  /// shows the question (object name "autosaveRecoveryBox") and returns true.
  bool offer(const QString& folder = autosaveFolder());
  /// Carries out `choice` (what the box's buttons do).
  void choose(RecoveryChoice choice);

 signals:
  /// The question was answered.
  void chosen(posturelab::gui::RecoveryChoice choice);

 private:
  MainWindow* window_;
  std::vector<OrphanedAutosave> orphans_;
  QMessageBox* box_ = nullptr;
};

/// Offers recovery on `window` (a new AutosaveRecovery owned by the window): true when asked.
bool offerAutosaveRecovery(MainWindow& window);

}  // namespace posturelab::gui
