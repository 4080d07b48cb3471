// SPDX-License-Identifier: GPL-3.0-or-later
// printSceneJson: the exact text of scene files: 2-space indents, arrays of plain values on one
// line, arrays of containers one entry a line, empty containers closed on their line, numbers
// in their shortest round-trip text.
#include <QtTest>

#include <string>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json_print.hpp"

using namespace posturelab;
using Json = nlohmann::ordered_json;

namespace {

std::string printed(const Json& value) {
  std::string out;
  printSceneJson(value, out);
  return out;
}

}  // namespace

class TestSceneJsonPrint : public QObject {
  Q_OBJECT

 private slots:
  void plainArraysAreRows() {
    const Json document = Json::parse(R"({"waypoints": [[0.0, 0.5, -0.25], [1, 2, 3]], "name": "a"})");
    QCOMPARE(QString::fromStdString(printed(document)),
             QString("{\n  \"waypoints\": [\n    [0.0, 0.5, -0.25],\n    [1, 2, 3]\n  ],\n  \"name\": \"a\"\n}"));
  }

  void nestedObjectsIndentTwoSpacesALevel() {
    const Json document = Json::parse(R"({"arm": {"base": [0.0, 0.0], "links": [{"length": 0.08}]}})");
    QCOMPARE(QString::fromStdString(printed(document)),
             QString("{\n  \"arm\": {\n    \"base\": [0.0, 0.0],\n    \"links\": [\n      {\n        \"length\": 0.08\n"
                     "      }\n    ]\n  }\n}"));
  }

  void emptyContainersAndScalars() {
    QCOMPARE(QString::fromStdString(printed(Json::parse(R"({"a": {}, "b": [], "c": null, "d": true})"))),
             QString("{\n  \"a\": {},\n  \"b\": [],\n  \"c\": null,\n  \"d\": true\n}"));
    QCOMPARE(QString::fromStdString(printed(Json::object())), QString("{}"));
    QCOMPARE(QString::fromStdString(printed(Json(0.1))), QString("0.1"));
  }

  void numbersReadBackBitForBit() {
    const double value = 0.1 + 0.2;
    const std::string text = printed(Json::array({value, 1e-300, -0.0}));
    QCOMPARE(QString::fromStdString(text), QString("[0.30000000000000004, 1e-300, -0.0]"));
    QCOMPARE(Json::parse(text)[0].get<double>(), value);
  }

  void keysAreEscaped() {
    Json object = Json::object();
    object["a\"b\n"] = 1;
    QCOMPARE(QString::fromStdString(printed(object)), QString("{\n  \"a\\\"b\\n\": 1\n}"));
  }
};

QTEST_APPLESS_MAIN(TestSceneJsonPrint)
#include "test_scene_json_print.moc"
