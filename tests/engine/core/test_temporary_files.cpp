// SPDX-License-Identifier: GPL-3.0-or-later
// The registry of this process's temporaries (engine/core/temporary_files.hpp), which an
// interrupted posturelab-cli empties from its signal handler: removeTemporaryFiles() unlinks
// exactly the remembered paths that exist, a forgotten one survives, a remembered path not
// created yet is no error, and beyond kMaxTemporaryFiles at once a path is not remembered
// while every earlier one still is.
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "posturelab/core/temporary_files.hpp"

using namespace posturelab;

namespace {

bool exists(const std::string& path) {
  struct stat info{};
  return ::stat(path.c_str(), &info) == 0;
}

void create(const std::string& path) { std::ofstream(path) << "staged"; }

}  // namespace

class TestTemporaryFiles : public QObject {
  Q_OBJECT

 private slots:
  void removeUnlinksTheRememberedOnly() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string staged = dir.filePath(".a.tmp-1").toStdString();
    const std::string renamed = dir.filePath(".b.tmp-2").toStdString();
    const std::string notYet = dir.filePath(".c.tmp-3").toStdString();
    const std::string user = dir.filePath("mine.txt").toStdString();
    for (const std::string* path : {&staged, &renamed, &notYet}) rememberTemporaryFile(*path);
    create(staged);
    create(renamed);
    create(user);
    forgetTemporaryFile(renamed);  // as after its rename into place
    removeTemporaryFiles();
    QVERIFY(!exists(staged));
    QVERIFY(exists(renamed));
    QVERIFY(exists(user));
    QVERIFY(!exists(notYet));
    for (const std::string* path : {&staged, &notYet}) forgetTemporaryFile(*path);
    // forgotten: a later removal leaves a file of that name alone
    create(staged);
    removeTemporaryFiles();
    QVERIFY(exists(staged));
  }

  void beyondTheLimitAPathIsNotRemembered() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    std::vector<std::string> paths;
    for (int k = 0; k <= kMaxTemporaryFiles; ++k) {
      paths.push_back(dir.filePath(QString(".t.tmp-%1").arg(k)).toStdString());
      rememberTemporaryFile(paths.back());
      create(paths.back());
    }
    removeTemporaryFiles();
    for (int k = 0; k < kMaxTemporaryFiles; ++k) QVERIFY2(!exists(paths[k]), paths[k].c_str());
    QVERIFY(exists(paths.back()));  // the one past the limit (best effort)
    for (const std::string& path : paths) forgetTemporaryFile(path);
    // every slot free again: a new path is remembered
    const std::string again = dir.filePath(".again.tmp-0").toStdString();
    rememberTemporaryFile(again);
    create(again);
    removeTemporaryFiles();
    QVERIFY(!exists(again));
    forgetTemporaryFile(again);
  }
};

QTEST_APPLESS_MAIN(TestTemporaryFiles)
#include "test_temporary_files.moc"
