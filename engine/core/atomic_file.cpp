// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/atomic_file.hpp"

#include "posturelab/core/temporary_files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace posturelab {
namespace {

std::string reasonOf(int error) { return std::strerror(error); }

/// fsync(2) of the file or folder at `path`: what the kernel holds of it goes to the disk.
/// Returns 0 or the errno of the failure. (Linux flushes a file's data through any descriptor
/// of it, so a read-only one will do.)
int syncToDisk(const std::string& path, bool folder) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
  if (fd < 0) return errno;
  int error = 0;
  while (::fsync(fd) != 0) {
    if (errno == EINTR) continue;
    error = errno;
    break;
  }
  ::close(fd);
  return error;
}

/// The folder a target lives in ("." for a bare file name).
std::string folderOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

/// Creates a new, empty hidden sibling ".<name>.tmp-<random>" of `target` that did not exist
/// before (O_EXCL), remembered for removal on an interrupt; its path, or the reason it failed.
Result<std::string> createTemporary(const std::filesystem::path& target) {
  std::random_device seed;
  int error = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    // Built by append: GCC 12 misreports operator+ here.
    std::string name(1, '.');
    name.append(target.filename().string()).append(".tmp-").append(std::to_string(seed()));
    std::string temporary = (target.parent_path() / name).string();
    rememberTemporaryFile(temporary);  // before it exists: an interrupt from here on removes it
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return temporary;
    }
    error = errno;
    forgetTemporaryFile(temporary);
    if (error != EEXIST) break;
  }
  return fail(FailureKind::Io, reasonOf(error));
}

}  // namespace

StagedFiles::~StagedFiles() {
  for (const Entry& entry : entries_) {
    std::error_code ignored;
    std::filesystem::remove(entry.temporary, ignored);
    forgetTemporaryFile(entry.temporary);
  }
}

Result<std::monostate> StagedFiles::stage(const std::string& path, const std::string& contents) {
  return stage(path, [&contents](std::ostream& file) {
    file.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  });
}

Result<std::monostate> StagedFiles::stage(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const auto created = createTemporary(std::filesystem::path(path));
  if (!created) return fail(FailureKind::Io, path + ": cannot write (" + created.error() + ")");
  const std::string& temporary = *created;
  const auto abandon = [&](const std::string& what, int reason) -> Result<std::monostate> {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    forgetTemporaryFile(temporary);
    return fail(FailureKind::Io, path + ": " + what + " (" + reasonOf(reason) + "); the file was not changed");
  };
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) return abandon("cannot write", errno);
    errno = 0;
    write(file);
    file.flush();
    // errno of the failed write (ENOSPC, EFBIG under ulimit -f with SIGXFSZ ignored)
    if (!file) return abandon("write failed", errno);
    file.close();
    if (!file) return abandon("write failed", errno);
  }
  // A file being replaced keeps its permissions; a new one gets the umask's (as any new file).
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && ::chmod(temporary.c_str(), existing.st_mode & 07777) != 0)
    return abandon("cannot set permissions", errno);
  if (const int failed = syncToDisk(temporary, false); failed != 0) return abandon("cannot flush to disk", failed);
  entries_.push_back({temporary, path});
  return std::monostate{};
}

Result<std::monostate> StagedFiles::commit() {
  std::set<std::string> folders;
  while (!entries_.empty()) {
    const Entry entry = entries_.front();
    std::error_code error;
    std::filesystem::rename(entry.temporary, entry.target, error);
    if (error) return fail(FailureKind::Io, entry.target + ": cannot move into place (" + error.message() + ")");
    forgetTemporaryFile(entry.temporary);
    entries_.erase(entries_.begin());
    folders.insert(folderOf(entry.target));
  }
  // The renames themselves reach the disk with the folders' entries. EINVAL: the file system
  // cannot sync a folder (nothing more can be done); anything else is an I/O error.
  for (const std::string& folder : folders)
    if (const int failed = syncToDisk(folder, true); failed != 0 && failed != EINVAL)
      return fail(FailureKind::Io, folder + ": the files were moved into place, but flushing the folder to disk failed (" +
                  reasonOf(failed) + ")");
  return std::monostate{};
}

Result<std::monostate> writeFileAtomically(const std::string& path, const std::string& contents) {
  StagedFiles files;
  if (auto staged = files.stage(path, contents); !staged) return staged;
  return files.commit();
}

Result<std::monostate> moveIntoPlaceDurably(const std::string& temporary, const std::string& target) {
  if (const int failed = syncToDisk(temporary, false); failed != 0)
    return fail(FailureKind::Io, target + ": cannot flush to disk (" + reasonOf(failed) + "); the file was not changed");
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) return fail(FailureKind::Io, target + ": cannot move into place (" + error.message() + ")");
  const std::string folder = folderOf(target);
  if (const int failed = syncToDisk(folder, true); failed != 0 && failed != EINVAL)
    return fail(FailureKind::Io, folder + ": the file was moved into place, but flushing the folder to disk failed (" +
                reasonOf(failed) + ")");
  return std::monostate{};
}

}  // namespace posturelab
