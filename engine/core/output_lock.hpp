// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One writer at a time for a set of files in a folder (a run's traces and summary, a sweep's
/// table and its .json, …): an advisory lock (flock(2), exclusive, never waited for) on the
/// hidden file `<folder>/.posturelab-<set>.lock`, held for the whole write. A second writer of
/// the same set is refused at once with a message naming the holder (process id, what it runs,
/// when it started), read from the lock file, so that no two writers interleave their renames
/// and leave a set whose files come from different runs (a summary naming a trace that is
/// missing or another run's). Different sets in one folder (the shards of a sweep) do not wait
/// for each other. The lock file stays in the folder: removing it could let a third writer lock
/// a new file while a second still holds the old one. The kernel releases the lock when its
/// holder exits, however it ends (a killed writer never leaves a stale lock).

#include <string>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// A held output lock; released when destroyed (or when the process ends).
class OutputLock {
 public:
  /// Takes the lock of `set` (a name such as "run" or "sweep-2-of-4") in `folder`, which must
  /// exist, and records `holder` (e.g. "posturelab-cli run"), this process's id and the time in
  /// it. Fails with FailureKind::Busy, "<folder> is being written by process <pid> (<holder>,
  /// started <UTC time>)", when another process holds it, or FailureKind::Io naming the reason.
  static Result<OutputLock> acquire(const std::string& folder, const std::string& set, const std::string& holder);

  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

  /// The lock file's path.
  const std::string& path() const { return path_; }

 private:
  OutputLock(int descriptor, std::string path) : descriptor_(descriptor), path_(std::move(path)) {}
  int descriptor_ = -1;
  std::string path_;
};

/// The lock file of `set` in `folder`: `<folder>/.posturelab-<set>.lock`.
std::string outputLockPath(const std::string& folder, const std::string& set);

}  // namespace posturelab
