// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: a real failed write, as on a full disk. Header-only (POSIX).

#include <csignal>

#include <sys/resource.h>

namespace posturelab::testing {

/// Lowers the soft limit on the size of files this process writes (RLIMIT_FSIZE) to `bytes`
/// and ignores SIGXFSZ, so that a write past the limit fails with EFBIG instead of killing the
/// test; restores both when it goes out of scope.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    previousHandler_ = std::signal(SIGXFSZ, SIG_IGN);
    installed_ = getrlimit(RLIMIT_FSIZE, &previous_) == 0;
    rlimit lowered = previous_;
    lowered.rlim_cur = bytes;
    installed_ = installed_ && setrlimit(RLIMIT_FSIZE, &lowered) == 0;
  }
  ~FileSizeLimit() {
    if (installed_) setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previousHandler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  /// True when the limit is in force.
  bool installed() const { return installed_; }

 private:
  rlimit previous_{};
  bool installed_ = false;
  void (*previousHandler_)(int) = SIG_DFL;
};

}  // namespace posturelab::testing
