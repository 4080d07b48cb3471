// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing files so that readers see either the old file or the whole new one, also across a
/// power cut: the contents go to a new temporary file in the target's folder (a hidden sibling,
/// created with the usual permissions, or the old file's), are written and fsync'ed, and the
/// temporary is renamed over the target; then the folder is fsync'ed so that the rename itself
/// is on disk. Several files can be staged first and moved into place together at the end.
/// Every save of the application goes through here: scene files, `run`'s traces, summary and
/// figures, `plan`, and the workbench's exports.

#include <string>
#include <variant>
#include <vector>

#include "engine/core/result.hpp"

namespace posturelab {

/// Files written to temporaries, moved into place by commit(); removed if never committed.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Writes `contents` to a new temporary next to `path` and flushes it to disk. Fails with
  /// "<path>: <what> (<reason>); the file was not changed", the temporary removed.
  Result<std::monostate> stage(const std::string& path, const std::string& contents);
  /// Renames every staged temporary over its target, in staging order, then flushes each
  /// target's folder. A failed rename stops there (the later temporaries are removed).
  Result<std::monostate> commit();

 private:
  struct Entry {
    std::string temporary, target;
  };
  std::vector<Entry> entries_;
};

/// Stages and commits one file.
Result<std::monostate> writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace posturelab
