// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The autosave folder, `$XDG_STATE_HOME/posturelab/autosave/` (default
/// `~/.local/state/posturelab/autosave/`): per workbench session `<session>.plab.json` (a valid
/// scene file: the modified document) and `<session>.json` (the sidecar: format
/// "posturelab-autosave", version 1, session, pid, original file or "", saved time in UTC, the
/// scene's name), both written atomically together (engine/core/atomic_file.hpp). A session
/// holds `.posturelab-session-<session>.lock` (engine/core/output_lock.hpp) from its first
/// autosave to its clean end, so that a running workbench's autosaves are never taken by
/// another: an autosave whose lock can be taken belongs to a session that did not end cleanly.

#include <QDateTime>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

#include "posturelab/core/output_lock.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"

namespace posturelab::gui {

/// The autosave folder (not created): $XDG_STATE_HOME, else ~/.local/state, then
/// posturelab/autosave; under QStandardPaths' test mode ~/.qttest/state/posturelab/autosave.
QString autosaveFolder();

/// What a sidecar says about one autosave.
struct AutosaveRecord {
  QString session;       ///< the session id (file names derive from it)
  qint64 pid = 0;        ///< the process that wrote it
  QString originalFile;  ///< the document's file when it was autosaved; empty: untitled
  QDateTime saved;       ///< when it was written (UTC)
  QString sceneName;     ///< the scene's "name"
};

/// One session's autosave files in `folder`.
class AutosaveStore {
 public:
  explicit AutosaveStore(QString folder, QString session);

  const QString& session() const { return session_; }
  QString scenePath() const;
  QString sidecarPath() const;

  /// Takes this session's lock (once), then writes the scene and the sidecar atomically.
  Result<std::monostate> write(const SceneFile& file, const QString& originalFile);
  /// Removes the scene and the sidecar (nothing else is kept for a clean document).
  void removeFiles();
  /// Removes the files and the lock file, and releases the lock (a clean end of the session).
  void end();
  /// Takes the lock of this (ended) session: false while its workbench still runs.
  bool claim();

 private:
  QString folder_, session_;
  std::optional<OutputLock> lock_;
};

/// An autosave left by a session that did not end cleanly, claimed (its lock held) until it is
/// recovered, discarded or dropped (kept for later).
struct OrphanedAutosave {
  AutosaveRecord record;
  std::unique_ptr<AutosaveStore> store;
};

/// The autosaves in `folder` whose session lock can be taken (their workbench is gone), newest
/// first; sidecars that cannot be read, and their scenes, are left as they are.
std::vector<OrphanedAutosave> claimOrphanedAutosaves(const QString& folder);

/// Reads the scene of an orphaned autosave (the scene loader's message on failure).
Result<SceneFile> readAutosavedScene(const AutosaveStore& store);

}  // namespace posturelab::gui
