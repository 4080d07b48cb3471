// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/temporary_files.hpp"

#include <atomic>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace posturelab {
namespace {

/// Each slot holds a heap copy of one path, or null. Written under the mutex by the program,
/// read without it by a signal handler (an atomic load of a pointer to a finished string).
std::atomic<char*> slots[kMaxTemporaryFiles];
std::mutex writers;

}  // namespace

void rememberTemporaryFile(const std::string& path) {
  char* copy = new char[path.size() + 1];
  std::memcpy(copy, path.c_str(), path.size() + 1);
  const std::lock_guard<std::mutex> lock(writers);
  for (auto& slot : slots) {
    if (slot.load() == nullptr) {
      slot.store(copy);
      return;
    }
  }
  delete[] copy;
}

void forgetTemporaryFile(const std::string& path) {
  const std::lock_guard<std::mutex> lock(writers);
  for (auto& slot : slots) {
    char* held = slot.load();
    if (held != nullptr && path == held) {
      slot.store(nullptr);
      delete[] held;
      return;
    }
  }
}

void removeTemporaryFiles() noexcept {
  for (auto& slot : slots) {
    const char* held = slot.load();
    if (held != nullptr) ::unlink(held);
  }
}

}  // namespace posturelab
