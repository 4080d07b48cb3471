// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Test helper: file permissions that bind root too. Header-only (Linux).
///
/// Root writes into a folder without write permission because of CAP_DAC_OVERRIDE; CI runs
/// the tests as root. Capabilities are per thread on Linux: this drops CAP_DAC_OVERRIDE,
/// CAP_DAC_READ_SEARCH and CAP_FOWNER from the calling thread's effective set (they stay in
/// its permitted set) and raises them again when it goes out of scope. Code that runs on the
/// calling thread in between is subject to the permission bits like any user; other threads
/// keep what they had. For a user without those capabilities it changes nothing.

#include <linux/capability.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace posturelab::testing {

class FilePermissionsEnforced {
 public:
  FilePermissionsEnforced() {
    if (!read(saved_)) return;
    __user_cap_data_struct lowered[2] = {saved_[0], saved_[1]};
    for (const int capability : kOverrides) lowered[capability / 32].effective &= ~(1u << (capability % 32));
    changed_ = write(lowered);
    __user_cap_data_struct now[2] = {};
    enforced_ = read(now);
    for (const int capability : kOverrides) {
      enforced_ = enforced_ && (now[capability / 32].effective & (1u << (capability % 32))) == 0;
    }
  }
  ~FilePermissionsEnforced() {
    if (changed_) write(saved_);
  }
  FilePermissionsEnforced(const FilePermissionsEnforced&) = delete;
  FilePermissionsEnforced& operator=(const FilePermissionsEnforced&) = delete;

  /// True when the calling thread holds none of the overriding capabilities.
  bool enforced() const { return enforced_; }

 private:
  static constexpr int kOverrides[] = {CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH, CAP_FOWNER};

  static bool read(__user_cap_data_struct (&data)[2]) {
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    return syscall(SYS_capget, &header, data) == 0;
  }
  static bool write(__user_cap_data_struct (&data)[2]) {
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    return syscall(SYS_capset, &header, data) == 0;
  }

  __user_cap_data_struct saved_[2] = {};
  bool changed_ = false;
  bool enforced_ = false;
};

}  // namespace posturelab::testing
