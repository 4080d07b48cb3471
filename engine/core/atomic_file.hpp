// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing files so that readers see either the old file or the whole new one, and so that
/// what was written survives a crash or power loss: the contents go to a new temporary file in
/// the same folder (created exclusively, remembered for removal on an interrupt,
/// engine/core/temporary_files.hpp), are flushed to the disk (fsync), and the temporary is
/// renamed over the target; then the folder is flushed, so the rename is on the disk too.
/// Several files can be staged first and moved into place together at the end. Every failure
/// is reported with the path and the reason; a failed stage leaves the target as it was.

#include <functional>
#include <iosfwd>
#include <string>
#include <variant>
#include <vector>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// Files written to temporaries, moved into place by commit(); removed if never committed.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Writes `contents` to a temporary next to `path` and flushes it to the disk; a file being
  /// replaced keeps its permissions. Fails naming the path and the reason.
  Result<std::monostate> stage(const std::string& path, const std::string& contents);
  /// Same, the contents written by `write` straight into the temporary's stream (nothing of
  /// the file's size is held in memory).
  Result<std::monostate> stage(const std::string& path, const std::function<void(std::ostream&)>& write);
  /// Renames every staged temporary over its target, in staging order, then flushes each
  /// target's folder to the disk (a file system that cannot flush folders, EINVAL, is accepted).
  Result<std::monostate> commit();

 private:
  struct Entry {
    std::string temporary, target;
  };
  std::vector<Entry> entries_;
};

/// Stages and commits one file.
Result<std::monostate> writeFileAtomically(const std::string& path, const std::string& contents);

/// For a writer that fills its own temporary (an encoder writing through its own descriptor):
/// flushes the closed file `temporary` to the disk, renames it over `target` and flushes the
/// target's folder, as commit() does for each staged file. On a failure before the rename the
/// target is unchanged (the temporary is left to the caller).
Result<std::monostate> moveIntoPlaceDurably(const std::string& temporary, const std::string& target);

}  // namespace posturelab
