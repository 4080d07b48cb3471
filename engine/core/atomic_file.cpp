// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace posturelab {
namespace {

std::string errnoText(int error) { return std::strerror(error); }

/// The folder `path` lives in ("." for a bare file name).
std::filesystem::path folderOf(const std::string& path) {
  const std::filesystem::path target(path);
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

Failure notChanged(const std::string& path, const std::string& what, int error) {
  return fail(path + ": " + what + " (" + errnoText(error) + "); the file was not changed");
}

/// Flushes a folder's entries (a rename in it) to disk; best effort: not every file system
/// can fsync a folder, and the rename has happened either way.
void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

StagedFiles::~StagedFiles() {
  for (const Entry& entry : entries_) ::unlink(entry.temporary.c_str());
}

Result<std::monostate> StagedFiles::stage(const std::string& path, const std::string& contents) {
  const std::filesystem::path folder = folderOf(path);
  // A hidden sibling ".<name>.tmp-<random>", created exclusively with mode 0666 less the umask
  // (what a plain new file gets); a file being replaced keeps its own permissions.
  std::random_device seed;
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
    // (built by append: GCC 12 misreports operator+ here)
    std::string name(1, '.');
    name.append(std::filesystem::path(path).filename().string()).append(".tmp-").append(std::to_string(seed()));
    temporary = (folder / name).string();
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) return notChanged(path, "cannot create a temporary file in " + folder.string(), errno);
  auto abandon = [&](const std::string& what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    return notChanged(path, what, error);
  };
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && ::fchmod(fd, existing.st_mode & 07777) != 0)
    return abandon("cannot set permissions");
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t count = ::write(fd, contents.data() + written, contents.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count == 0) errno = EIO;
    if (count <= 0) return abandon("cannot write");
    written += static_cast<std::size_t>(count);
  }
  if (::fsync(fd) != 0) return abandon("cannot flush to disk");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    return notChanged(path, "cannot close", error);
  }
  entries_.push_back({temporary, path});
  return std::monostate{};
}

Result<std::monostate> StagedFiles::commit() {
  std::vector<std::filesystem::path> folders;
  while (!entries_.empty()) {
    const Entry entry = entries_.front();
    if (::rename(entry.temporary.c_str(), entry.target.c_str()) != 0)
      return notChanged(entry.target, "cannot move into place", errno);
    entries_.erase(entries_.begin());
    const std::filesystem::path folder = folderOf(entry.target);
    bool seen = false;
    for (const auto& f : folders) seen = seen || f == folder;
    if (!seen) folders.push_back(folder);
  }
  for (const auto& folder : folders) syncFolder(folder);
  return std::monostate{};
}

Result<std::monostate> writeFileAtomically(const std::string& path, const std::string& contents) {
  StagedFiles files;
  if (auto staged = files.stage(path, contents); !staged) return staged;
  return files.commit();
}

}  // namespace posturelab
