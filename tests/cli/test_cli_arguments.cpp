// SPDX-License-Identifier: GPL-3.0-or-later
// The command-line front's dispatcher and argument reader.
#include <QtTest>

#include <sstream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli.hpp"

using posturelab::cli::Arguments;

class TestCliArguments : public QObject {
  Q_OBJECT
 private slots:
  void negativeNumbersAreValues() {
    const auto parsed = Arguments::parse({"--x", "-0.3", "--posture", "1", "-2", "3e-1", "--exact-tip"},
                                         {{"--x", 1}, {"--posture", 3}, {"--exact-tip", 0}});
    QVERIFY2(parsed.ok(), parsed.error().c_str());
    QCOMPARE(*parsed->number("--x"), -0.3);
    QCOMPARE(*parsed->number("--posture", 1), -2.0);
    QCOMPARE(*parsed->number("--posture", 2), 0.3);
    QVERIFY(parsed->has("--exact-tip"));
  }
  void refusesUnknownRepeatedAndShort() {
    QVERIFY(!Arguments::parse({"--nope", "1"}, {{"--x", 1}}).ok());
    QVERIFY(!Arguments::parse({"--x", "1", "--x", "2"}, {{"--x", 1}}).ok());
    const auto shortOfValues = Arguments::parse({"--posture", "1", "2"}, {{"--posture", 3}});
    QVERIFY(!shortOfValues.ok());
    QVERIFY(shortOfValues.error().find("--posture") != std::string::npos);
  }
  void numbersAreStrict() {
    QVERIFY(!posturelab::cli::parseNumber("1.5x", "--x").ok());
    QVERIFY(!posturelab::cli::parseNumber("nan", "--x").ok());
    QVERIFY(!posturelab::cli::parseNumber("inf", "--x").ok());
    QVERIFY(!posturelab::cli::parseNumber("", "--x").ok());
    const auto parsed = Arguments::parse({"--links", "0"}, {{"--links", 1}});
    QVERIFY(!parsed->integer("--links", 1, 100000).ok());
  }
  void helpListsEveryCommandAndUnknownFails() {
    std::ostringstream out, err;
    QCOMPARE(posturelab::cli::runCli({"--help"}, out, err), 0);
    for (const char* command : {"ik", "fk"}) QVERIFY(out.str().find(command) != std::string::npos);
    std::ostringstream out2, err2;
    QCOMPARE(posturelab::cli::runCli({"frobnicate"}, out2, err2), 2);
    QVERIFY(err2.str().find("frobnicate") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestCliArguments)
#include "test_cli_arguments.moc"
