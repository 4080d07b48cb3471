// SPDX-License-Identifier: GPL-3.0-or-later
// parseGuardedJson: members kept in file order, and the refusals of the parse itself, each with
// the JSON pointer of where it happened: nesting deeper than kMaxJsonDepth, a key given twice
// in one object (at any depth, in arrays too), malformed text with its line and column.
// parseKeptJson gives back a kept value, or a discarded one for text that is not JSON.
#include <QtTest>

#include <string>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json_guard.hpp"

using namespace posturelab;
using Json = nlohmann::ordered_json;

namespace {

QString refusal(const Result<Json>& parsed) {
  return parsed ? QString("(parsed)") : QString::fromStdString(parsed.error());
}

std::string repeated(const std::string& part, int count) {
  std::string text;
  for (int k = 0; k < count; ++k) text += part;
  return text;
}

}  // namespace

class TestSceneJsonGuard : public QObject {
  Q_OBJECT

 private slots:
  void membersKeepTheirOrder() {
    const auto parsed = parseGuardedJson(R"({"z": 1, "a": {"y": [true, null], "b": "x"}, "m": 2.5})");
    QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().c_str());
    QCOMPARE(QString::fromStdString(parsed->dump()), QString(R"({"z":1,"a":{"y":[true,null],"b":"x"},"m":2.5})"));
  }

  void nestingDeeperThanTheLimitIsRefusedWhereItHappens() {
    const int depth = kMaxJsonDepth + 44;
    const std::string text = "{\"x\": " + repeated("[", depth) + repeated("]", depth) + "}";
    // The document object and 255 arrays are open when the 256th array would make 257 levels.
    const QString expected = QString::fromStdString("/x" + repeated("/0", kMaxJsonDepth - 1) + ": nested deeper than " +
                                                    std::to_string(kMaxJsonDepth) + " levels (a scene needs 4)");
    QCOMPARE(refusal(parseGuardedJson(text)), expected);
    const std::string atLimit = "{\"x\": " + repeated("[", kMaxJsonDepth - 1) + repeated("]", kMaxJsonDepth - 1) + "}";
    QVERIFY(parseGuardedJson(atLimit).ok());
  }

  void aKeyGivenTwiceIsRefusedWithItsPointer() {
    QCOMPARE(refusal(parseGuardedJson(R"({"a": [{"k": 1}, {"k": 2, "j": 0, "k": 3}]})")),
             QString("/a/1/k: duplicate key (given twice in one object)"));
    QCOMPARE(refusal(parseGuardedJson(R"({"a/b~": 1, "a/b~": 2})")),
             QString("/a~1b~0: duplicate key (given twice in one object)"));
    // The same key in two objects is no duplicate.
    QVERIFY(parseGuardedJson(R"([{"k": 1}, {"k": 2}])").ok());
  }

  void malformedTextNamesLineAndColumn() {
    QCOMPARE(refusal(parseGuardedJson("{\n  \"a\" 1\n}")).left(std::string("malformed JSON at line 2, column").size()),
             QString("malformed JSON at line 2, column"));
    QCOMPARE(refusal(parseGuardedJson("[0,\n 1e400]")),
             QString("malformed JSON at line 2, column 2: number overflow parsing '1e400'"));
  }

  void keptTextComesBack() {
    QCOMPARE(QString::fromStdString(parseKeptJson(R"({"b": [1, {"c": "d"}], "a": 0})").dump()),
             QString(R"({"b":[1,{"c":"d"}],"a":0})"));
    QVERIFY(parseKeptJson("{").is_discarded());
    QVERIFY(parseKeptJson(R"({"k": 1, "k": 2})").is_discarded());
  }
};

QTEST_APPLESS_MAIN(TestSceneJsonGuard)
#include "test_scene_json_guard.moc"
