// SPDX-License-Identifier: GPL-3.0-or-later
// StagedFiles / writeFileAtomically: readers see the old file or the whole new one; a failed
// write (a real one: RLIMIT_FSIZE makes write(2) fail with EFBIG) leaves the old file and no
// temporary behind; the replaced file keeps its permissions.

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "posturelab/core/atomic_file.hpp"
#include "support/file_size_limit.hpp"

using namespace posturelab;

namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// The names in `folder`, sorted (hidden temporaries included).
std::vector<std::string> entriesOf(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

class TestAtomicFile : public QObject {
  Q_OBJECT

 private slots:
  void stagedFilesAppearTogetherOnCommit() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::filesystem::path folder = dir.path().toStdString();
    writeText(folder / "old.txt", "old contents\n");
    ::chmod((folder / "old.txt").c_str(), 0640);
    {
      StagedFiles files;
      QVERIFY(files.stage((folder / "old.txt").string(), std::string("new contents\n")).ok());
      QVERIFY(files.stage((folder / "new.csv").string(), [](std::ostream& out) { out << "a,b\n1,2\n"; }).ok());
      // Before commit: the old file as it was, the new one absent, two hidden temporaries.
      QCOMPARE(readText(folder / "old.txt"), std::string("old contents\n"));
      QVERIFY(!std::filesystem::exists(folder / "new.csv"));
      QCOMPARE(entriesOf(folder).size(), std::size_t{3});
      const auto committed = files.commit();
      QVERIFY2(committed.ok(), committed.error().c_str());
    }
    QCOMPARE(readText(folder / "old.txt"), std::string("new contents\n"));
    QCOMPARE(readText(folder / "new.csv"), std::string("a,b\n1,2\n"));
    QCOMPARE(entriesOf(folder), (std::vector<std::string>{"new.csv", "old.txt"}));  // no temporary left
    struct stat status {};
    QCOMPARE(::stat((folder / "old.txt").c_str(), &status), 0);
    QCOMPARE(status.st_mode & 07777, static_cast<mode_t>(0640));  // the replaced file's permissions kept
  }

  void uncommittedFilesLeaveNothing() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::filesystem::path folder = dir.path().toStdString();
    writeText(folder / "kept.txt", "kept\n");
    {
      StagedFiles files;
      QVERIFY(files.stage((folder / "kept.txt").string(), std::string("replaced\n")).ok());
    }
    QCOMPARE(readText(folder / "kept.txt"), std::string("kept\n"));
    QCOMPARE(entriesOf(folder), std::vector<std::string>{"kept.txt"});
  }

  void failedWriteKeepsTheOldFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::filesystem::path folder = dir.path().toStdString();
    const std::filesystem::path target = folder / "big.txt";
    writeText(target, "small\n");
    Result<std::monostate> written = std::monostate{};
    {
      const testing::FileSizeLimit limit(4096);
      QVERIFY(limit.installed());
      written = writeFileAtomically(target.string(), std::string(1 << 20, 'x'));
    }
    QVERIFY(!written.ok());
    QVERIFY2(written.error().find(target.string()) == 0, written.error().c_str());
    QVERIFY2(written.error().find(std::strerror(EFBIG)) != std::string::npos, written.error().c_str());
    QCOMPARE(readText(target), std::string("small\n"));
    QCOMPARE(entriesOf(folder), std::vector<std::string>{"big.txt"});
    // The same write without the limit goes through.
    const auto again = writeFileAtomically(target.string(), std::string(1 << 20, 'x'));
    QVERIFY2(again.ok(), again.error().c_str());
    QCOMPARE(std::filesystem::file_size(target), std::uintmax_t{1} << 20);
  }

  void missingFolderIsNamed() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string target = (std::filesystem::path(dir.path().toStdString()) / "no-such-folder" / "x.txt").string();
    const auto written = writeFileAtomically(target, "x");
    QVERIFY(!written.ok());
    QVERIFY2(written.error().find(target + ": cannot write (") == 0, written.error().c_str());
    QVERIFY(!std::filesystem::exists(target));
  }
};

QTEST_APPLESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
