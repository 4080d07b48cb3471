// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/output_lock.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <utility>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

namespace posturelab {
namespace {

/// The lock file's record: "pid <n>\nholder <text>\nstarted <UTC time>\n".
struct HolderRecord {
  long long pid = 0;
  std::string holder, started;
};

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

std::string readAll(int descriptor) {
  std::string text;
  char buffer[512];
  off_t offset = 0;
  while (text.size() < 4096) {
    const ssize_t got = ::pread(descriptor, buffer, sizeof buffer, offset);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    offset += got;
  }
  return text;
}

HolderRecord parseRecord(const std::string& text) {
  HolderRecord record;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    const std::string key = line.substr(0, space), value = line.substr(space + 1);
    if (key == "pid") {
      try {
        record.pid = std::stoll(value);
      } catch (...) {
        record.pid = 0;
      }
    } else if (key == "holder") {
      record.holder = value;
    } else if (key == "started") {
      record.started = value;
    }
  }
  return record;
}

/// Who holds the lock, as the refusal names it. The holder writes its record right after it
/// locks: a record read in between (empty, or a dead earlier holder's) names no process.
std::string describeHolder(int descriptor) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    const HolderRecord record = parseRecord(readAll(descriptor));
    const bool alive = record.pid > 0 && (::kill(static_cast<pid_t>(record.pid), 0) == 0 || errno == EPERM);
    if (alive)
      return "process " + std::to_string(record.pid) + " (" + (record.holder.empty() ? "unknown" : record.holder) +
             (record.started.empty() ? std::string() : ", started " + record.started) + ")";
    ::usleep(1000);
  }
  return "another process";
}

}  // namespace

std::string outputLockPath(const std::string& folder, const std::string& set) {
  return (std::filesystem::path(folder) / (".posturelab-" + set + ".lock")).string();
}

Result<OutputLock> OutputLock::acquire(const std::string& folder, const std::string& set, const std::string& holder) {
  std::string path = outputLockPath(folder, set);
  const int descriptor = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (descriptor < 0)
    return fail(FailureKind::Io, folder + ": cannot lock for writing (" + path + ": " + std::strerror(errno) + ")");
  int locked = 0;
  while ((locked = ::flock(descriptor, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (locked != 0) {
    const int error = errno;
    if (error == EWOULDBLOCK) {
      std::string message = folder + " is being written by " + describeHolder(descriptor) +
                            "; wait for it to finish or choose another --out folder";
      ::close(descriptor);
      return fail(FailureKind::Busy, std::move(message));
    }
    ::close(descriptor);
    return fail(FailureKind::Io, folder + ": cannot lock for writing (" + std::strerror(error) + ")");
  }
  const std::string record =
      "pid " + std::to_string(static_cast<long long>(::getpid())) + "\nholder " + holder + "\nstarted " + utcNow() + "\n";
  // Best effort: the record only names the holder in another writer's message.
  if (::ftruncate(descriptor, 0) == 0) {
    const ssize_t wrote = ::pwrite(descriptor, record.data(), record.size(), 0);
    static_cast<void>(wrote);
  }
  return OutputLock(descriptor, std::move(path));
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : descriptor_(std::exchange(other.descriptor_, -1)), path_(std::move(other.path_)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    if (descriptor_ >= 0) ::close(descriptor_);
    descriptor_ = std::exchange(other.descriptor_, -1);
    path_ = std::move(other.path_);
  }
  return *this;
}

OutputLock::~OutputLock() {
  if (descriptor_ >= 0) ::close(descriptor_);  // closing the last descriptor releases the lock
}

}  // namespace posturelab
