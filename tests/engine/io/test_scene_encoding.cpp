// SPDX-License-Identifier: GPL-3.0-or-later
// foreignEncoding: UTF-16 and UTF-32 recognised by their byte-order marks and by the zero bytes
// around ASCII, UTF-8 (with or without its mark) and short or empty text let through.
#include <QtTest>

#include <string>

#include "posturelab/io/scene_encoding.hpp"

using namespace posturelab;

namespace {

/// The name foreignEncoding gives, or "UTF-8?" for none.
QString encodingOf(const std::string& bytes) {
  const char* name = foreignEncoding(bytes);
  return name ? QString(name) : QString("UTF-8?");
}

}  // namespace

class TestSceneEncoding : public QObject {
  Q_OBJECT

 private slots:
  void byteOrderMarksNameTheEncoding() {
    QCOMPARE(encodingOf(std::string("\xFE\xFF\0{", 4)), QString("UTF-16"));
    QCOMPARE(encodingOf(std::string("\xFF\xFE{\0", 4)), QString("UTF-16"));
    QCOMPARE(encodingOf(std::string("\0\0\xFE\xFF", 4)), QString("UTF-32"));
    QCOMPARE(encodingOf(std::string("\xFF\xFE\0\0", 4)), QString("UTF-32"));
  }

  void zeroBytesAroundAsciiNameTheEncoding() {
    QCOMPARE(encodingOf(std::string("{\0\"\0", 4)), QString("UTF-16"));
    QCOMPARE(encodingOf(std::string("\0{\0\"", 4)), QString("UTF-16"));
    QCOMPARE(encodingOf(std::string("{\0\0\0", 4)), QString("UTF-32"));
    QCOMPARE(encodingOf(std::string("\0\0\0{", 4)), QString("UTF-32"));
  }

  void utf8PassesWithOrWithoutItsMark() {
    QCOMPARE(encodingOf("{\"format\": \"posturelab-scene\"}"), QString("UTF-8?"));
    QCOMPARE(encodingOf("\xEF\xBB\xBF{}"), QString("UTF-8?"));
    QCOMPARE(encodingOf("{\"name\": \"\xC3\xA9t\xC3\xA9\"}"), QString("UTF-8?"));
    QCOMPARE(encodingOf(""), QString("UTF-8?"));
    QCOMPARE(encodingOf("{"), QString("UTF-8?"));
  }
};

QTEST_APPLESS_MAIN(TestSceneEncoding)
#include "test_scene_encoding.moc"
