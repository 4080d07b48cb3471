// SPDX-License-Identifier: GPL-3.0-or-later
// printableText (engine/core/message_text.hpp): user text in a one-line message. Control
// characters become escapes (the named ones, \u00XX for the rest and DEL), UTF-8 and every
// other byte stay as given, and a text longer than the limit is cut at a character boundary
// and marked "...".
#include <QTest>

#include <string>

#include "posturelab/core/message_text.hpp"

using namespace posturelab;

class TestMessageText : public QObject {
  Q_OBJECT

 private slots:
  void plainTextIsKept() {
    QCOMPARE(printableText("obstacle 3"), std::string("obstacle 3"));
    QCOMPARE(printableText(""), std::string());
    QCOMPARE(printableText("Grüße, 障害物"), std::string("Grüße, 障害物"));
  }

  void controlCharactersAreEscaped() {
    QCOMPARE(printableText("a\nb\tc\rd\be\ff"), std::string("a\\nb\\tc\\rd\\be\\ff"));
    QCOMPARE(printableText(std::string("nul\0x", 5)), std::string("nul\\u0000x"));
    QCOMPARE(printableText("\x1b[31m"), std::string("\\u001b[31m"));
    QCOMPARE(printableText("\x1f\x7f"), std::string("\\u001f\\u007f"));
    // nothing of the result is a control character: the message stays one line
    std::string every;
    for (int c = 0; c < 0x80; ++c) every += static_cast<char>(c);
    const std::string escaped = printableText(every, every.size());
    for (const char c : escaped) QVERIFY(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f);
  }

  void longTextIsCutAtTheLimit() {
    const std::string exact(kMessageTextBytes, 'x');
    QCOMPARE(printableText(exact), exact);  // at the limit: not cut
    QCOMPARE(printableText(exact + "y"), exact + "...");
    QCOMPARE(printableText("abcdef", 3), std::string("abc..."));
    QCOMPARE(printableText("abc", 0), std::string("..."));
  }

  void aCutNeverSplitsACharacter() {
    // "ü" is two bytes (C3 BC), "障" three (E9 9A 9C): a limit inside one backs up before it
    QCOMPARE(printableText("aü", 2), std::string("a..."));
    QCOMPARE(printableText("aü", 3), std::string("aü"));
    QCOMPARE(printableText("a障b", 2), std::string("a..."));
    QCOMPARE(printableText("a障b", 3), std::string("a..."));
    QCOMPARE(printableText("a障b", 4), std::string("a障..."));
  }

  void theLimitCountsTheGivenBytesNotTheEscapes() {
    // cut first (at the limit of the given text), escaped after
    QCOMPARE(printableText("\n\n\n\n", 2), std::string("\\n\\n..."));
  }
};

QTEST_APPLESS_MAIN(TestMessageText)
#include "test_message_text.moc"
