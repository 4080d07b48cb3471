// SPDX-License-Identifier: GPL-3.0-or-later
// An exported GIF gets the permissions every other written file gets (0666 less the umask),
// not the 0600 of giflib's own open.

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

#include <cstdint>
#include <fstream>
#include <vector>

#include "app/gui/export/gif_writer.hpp"

using namespace posturelab;

namespace {

/// The permission bits of `path`; −1 when it cannot be read.
int modeOf(const QString& path) {
  struct stat info {};
  if (::stat(QFile::encodeName(path).constData(), &info) != 0) return -1;
  return static_cast<int>(info.st_mode & 07777);
}

}  // namespace

class TestGuiGifMode : public QObject {
  Q_OBJECT
 private slots:
  void gifHasTheModeOfOtherFiles();
};

void TestGuiGifMode::gifHasTheModeOfOtherFiles() {
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  const mode_t previous = ::umask(022);
  const QString plain = folder.filePath("plain.txt");
  { std::ofstream(plain.toStdString()) << "x"; }
  const QString path = folder.filePath("run.gif");
  gui::GifWriter writer;
  constexpr int kSide = 4;
  QVERIFY(writer.open(path.toStdString(), kSide, kSide, 4).ok());
  const std::vector<std::uint8_t> pixels(kSide * kSide * 4, 200);
  QVERIFY(writer.addFrame(pixels.data(), kSide * 4).ok());
  QVERIFY(writer.finish().ok());
  ::umask(previous);
  QCOMPARE(modeOf(plain), 0644);
  QCOMPARE(modeOf(path), 0644);
}

QTEST_GUILESS_MAIN(TestGuiGifMode)
#include "test_gui_gif_mode.moc"
