// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/core/atomic_file.hpp"

#include "engine/core/temporary_files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace posturelab {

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
  const std::filesystem::path target(path);
  std::random_device seed;
  // A hidden sibling: ".<name>.tmp-<random>" (built by append: GCC 12 misreports operator+ here).
  std::string name(1, '.');
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(seed()));
  const std::string temporary = (target.parent_path() / name).string();
  rememberTemporaryFile(temporary);  // before it exists: an interrupt from here on removes it
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      const std::string reason = std::strerror(errno);
      forgetTemporaryFile(temporary);
      return fail(path + ": cannot write (" + reason + ")");
    }
    errno = 0;
    write(file);
    file.flush();
    if (!file) {
      // errno of the failed write (ENOSPC, EFBIG under ulimit -f with SIGXFSZ ignored)
      const std::string reason = std::strerror(errno);
      file.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      forgetTemporaryFile(temporary);
      return fail(path + ": write failed (" + reason + ")");
    }
    file.close();
    if (!file) {
      const std::string reason = std::strerror(errno);
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      forgetTemporaryFile(temporary);
      return fail(path + ": write failed (" + reason + ")");
    }
  }
  entries_.push_back({temporary, path});
  return std::monostate{};
}

Result<std::monostate> StagedFiles::commit() {
  while (!entries_.empty()) {
    const Entry entry = entries_.front();
    std::error_code error;
    std::filesystem::rename(entry.temporary, entry.target, error);
    if (error) return fail(entry.target + ": cannot move into place (" + error.message() + ")");
    forgetTemporaryFile(entry.temporary);
    entries_.erase(entries_.begin());
  }
  return std::monostate{};
}

Result<std::monostate> writeFileAtomically(const std::string& path, const std::string& contents) {
  StagedFiles files;
  if (auto staged = files.stage(path, contents); !staged) return staged;
  return files.commit();
}

}  // namespace posturelab
