// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile scene files (issue 14): nesting that would exhaust the stack, huge values in
// messages, duplicate keys, UTF-16/32 text, oversized files, too many values, magnitudes at
// which the arithmetic means nothing. Each is refused with one line naming the place.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/model/scene.hpp"

using namespace posturelab;
using Json = nlohmann::ordered_json;

namespace {

/// Nesting far beyond the parser's limit (the issue's reproduction: 100 000 levels).
constexpr int kHostileDepth = 100000;

std::string goodText() {
  return R"({"format": "posturelab-scene", "version": 1, "name": "test",
    "arm": {"links": 4, "link_length": 0.1, "link_mass": 0.2},
    "path": {"waypoints": [[0, 0, 0], [0.2, 0.1, 0.3]]},
    "obstacles": [{"type": "circle", "center": [0.3, 0.25], "radius": 0.05}]})";
}

Json goodDocument() { return Json::parse(goodText()); }

std::string nested(int depth) { return std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']'); }

/// goodText() with `"key": VALUE` added as the first member of the top-level object.
std::string withMember(const std::string& key, const std::string& value) {
  std::string text = goodText();
  text.insert(1, "\"" + key + "\": " + value + ", ");
  return text;
}

QString refusal(const Result<Scene>& scene) {
  return scene.ok() ? QString("(accepted)") : QString::fromStdString(scene.error());
}

/// UTF-16 (little or big endian, with or without BOM) of ASCII text.
std::string utf16(const std::string& text, bool little, bool bom) {
  std::string out;
  if (bom) out += little ? "\xFF\xFE" : "\xFE\xFF";
  for (char c : text) {
    if (little) {
      out += c;
      out += '\0';
    } else {
      out += '\0';
      out += c;
    }
  }
  return out;
}

}  // namespace

class TestSceneHostile : public QObject {
  Q_OBJECT
 private slots:
  void deepNestingIsRefusedWithThePlace_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("pointer");
    QTest::newRow("top level") << QString::fromStdString(nested(kHostileDepth)) << "/0/0/0";
    QTest::newRow("unknown key") << QString::fromStdString(withMember("extra", nested(kHostileDepth))) << "/extra/0/0";
    QTest::newRow("name") << QString::fromStdString(goodText()).replace("\"name\": \"test\"", QString::fromStdString("\"name\": " + nested(kHostileDepth)))
                          << "/name/0/0";
    std::string objects;
    for (int k = 0; k < kHostileDepth; ++k) objects += "{\"a\":";
    objects += "0" + std::string(kHostileDepth, '}');
    QTest::newRow("objects") << QString::fromStdString(objects) << "/a/a/a";
  }
  void deepNestingIsRefusedWithThePlace() {
    QFETCH(QString, text);
    QFETCH(QString, pointer);
    const auto scene = parseScene(text.toStdString());
    const QString message = refusal(scene);
    QVERIFY2(!scene.ok(), qPrintable(message));
    QVERIFY2(message.startsWith(pointer), qPrintable(message.left(200)));
    QVERIFY2(message.contains("nested deeper than 256 levels"), qPrintable(message.left(200)));
    QVERIFY(!message.contains('\n'));
  }

  void nestingWithinTheLimitIsKeptAsAnUnknownKey() {
    // 200 levels under an unknown key: accepted, kept, and written back the same.
    const auto scene = parseScene(withMember("extra", nested(200)));
    QVERIFY2(scene.ok(), qPrintable(refusal(scene)));
    const auto again = parseScene(sceneToJson(*scene));
    QVERIFY2(again.ok(), qPrintable(refusal(again)));
    QVERIFY(*again == *scene);
  }

  void longArraysAndObjectsUnderAnUnknownKeyAreKeptInOrder() {
    // 100 000 members of one object and 100 000 objects in one array, under unknown keys: the
    // parse is linear in both (it was quadratic: nlohmann's builders rescan the enclosing array
    // after each object, and search an ordered object's keys before each insertion), the
    // members keep their order, and the file's own duplicate check still works at the end.
    constexpr int kCount = 100000;
    std::string members = "{";
    std::string objects = "[";
    for (int k = 0; k < kCount; ++k) {
      members += (k ? ",\"k" : "\"k") + std::to_string(kCount - k) + "\":" + std::to_string(k);
      objects += (k ? ",{\"i\":" : "{\"i\":") + std::to_string(k) + "}";
    }
    const auto file = parseSceneFile(withMember("x_objects", objects + "]").insert(1, "\"x_members\": " + members + "}, "));
    QVERIFY2(file.ok(), file.ok() ? "" : file.error().c_str());
    const std::string written = sceneToJson(*file);
    // Read back with nlohmann's plain json (sorted keys; its ordered_json would be quadratic).
    const nlohmann::json again = nlohmann::json::parse(written);
    QCOMPARE(again["x_members"].size(), std::size_t{kCount});
    QCOMPARE(again["x_members"]["k" + std::to_string(kCount)].get<int>(), 0);
    QCOMPARE(again["x_members"]["k1"].get<int>(), kCount - 1);
    QVERIFY(written.find("\"k" + std::to_string(kCount) + "\"") < written.find("\"k1\""));  // the file's order
    QCOMPARE(again["x_objects"].size(), std::size_t{kCount});
    QCOMPARE(again["x_objects"][kCount - 1]["i"].get<int>(), kCount - 1);
    const auto twice = parseScene(withMember("x_members", members + ",\"k1\":0}"));
    QCOMPARE(refusal(twice), QString("/x_members/k1: duplicate key (given twice in one object)"));
  }

  void messagesPreviewValuesWithoutDumpingThem() {
    // A 100 000-entry array where a string belongs: the message says what it is, briefly.
    std::string big = "[0";
    for (int k = 1; k < 100000; ++k) big += ",0";
    big += "]";
    Json document = goodDocument();
    document["name"] = Json::parse(big);
    const auto scene = parseScene(document.dump());
    QVERIFY(!scene.ok());
    QCOMPARE(refusal(scene), QString("/name: expected a string, got array of 100000 entries"));
    // A long string where a number belongs: cut at a character boundary (é is two bytes).
    document = goodDocument();
    document["arm"]["link_mass"] = std::string(36, 'x') + "\xC3\xA9" + std::string(1000, 'y');
    const auto cut = parseScene(document.dump());
    QVERIFY(!cut.ok());
    QVERIFY2(refusal(cut).startsWith("/arm/link_mass: expected a number, got string \"xxxx"), qPrintable(refusal(cut)));
    QVERIFY2(refusal(cut).size() < 120, qPrintable(refusal(cut)));
    // An object where a version belongs.
    document = goodDocument();
    document["version"] = Json::object({{"a", nested(10)}});
    QCOMPARE(refusal(parseScene(document.dump())), QString("/version: unsupported version object of 1 key (this build reads version 1)"));
  }

  void duplicateKeysAreRefusedWithThePointer_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("top level") << QString::fromStdString(withMember("name", "\"first\""))
                               << "/name: duplicate key (given twice in one object)";
    std::string arm = goodText();
    arm.replace(arm.find("\"links\": 4"), 10, "\"links\": 4, \"links\": 5");
    QTest::newRow("in arm") << QString::fromStdString(arm) << "/arm/links: duplicate key (given twice in one object)";
    std::string obstacle = goodText();
    obstacle.replace(obstacle.find("\"radius\": 0.05"), 14, "\"radius\": 0.05, \"radius\": 0.5");
    QTest::newRow("in an obstacle") << QString::fromStdString(obstacle)
                                    << "/obstacles/0/radius: duplicate key (given twice in one object)";
    QTest::newRow("escaped key") << QString::fromStdString(withMember("a/b", "1, \"a/b\": 2"))
                                 << "/a~1b: duplicate key (given twice in one object)";
    // Found by fuzz_scene_loader: a key holding a newline split the message into two lines.
    QTest::newRow("control characters in the key")
        << QString::fromStdString(withMember("a\\nb\\u0001", "1, \"a\\nb\\u0001\": 2"))
        << "/a\\nb\\u0001: duplicate key (given twice in one object)";
    const std::string longKey(100, 'k');
    QTest::newRow("long key") << QString::fromStdString(withMember(longKey, "1, \"" + longKey + "\": 2"))
                              << QString::fromStdString("/" + std::string(64, 'k') + "...: duplicate key (given twice in one object)");
  }
  void duplicateKeysAreRefusedWithThePointer() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(refusal(parseScene(text.toStdString())), message);
  }

  void userTextInARefusalIsOneLine() {
    // Names a user wrote are quoted with their control characters escaped and long ones cut.
    Json document = goodDocument();
    document["simulation"] = Json::object({{"integrator", "rk\n4"}});
    const QString integrator = refusal(parseScene(document.dump()));
    QVERIFY2(integrator.startsWith("/simulation/integrator: unknown integrator 'rk\\n4' (accepted: "), qPrintable(integrator));
    document = goodDocument();
    document["format"] = std::string(200, 'f') + "\n";
    const QString format = refusal(parseScene(document.dump()));
    QCOMPARE(format, QString::fromStdString("/format: unsupported format '" + std::string(64, 'f') +
                                            "...' (expected \"posturelab-scene\")"));
    document = goodDocument();
    document["arm"]["inertia"] = "beam\r\x7f";
    const QString inertia = refusal(parseScene(document.dump()));
    QVERIFY2(inertia.startsWith("/arm/inertia: unknown inertia 'beam\\r\\u007f' (accepted: "), qPrintable(inertia));
  }

  void utf16AndUtf32AreNamed() {
    for (const bool little : {true, false})
      for (const bool bom : {true, false})
        QCOMPARE(refusal(parseScene(utf16(goodText(), little, bom))), QString("the file is UTF-16; save it as UTF-8"));
    QCOMPARE(refusal(parseScene(std::string("\xFF\xFE\0\0{\0\0\0", 8))), QString("the file is UTF-32; save it as UTF-8"));
    // UTF-8 with a byte-order mark is still UTF-8.
    const auto bom = parseScene("\xEF\xBB\xBF" + goodText());
    QVERIFY2(bom.ok(), qPrintable(refusal(bom)));
    // Through the file loader, the message names the file.
    const std::string path = (std::filesystem::temp_directory_path() / ("hostile-utf16-" + std::to_string(::getpid()) + ".json")).string();
    std::ofstream(path, std::ios::binary) << utf16(goodText(), true, true);
    QCOMPARE(refusal(loadSceneFile(path)), QString::fromStdString(path + ": the file is UTF-16; save it as UTF-8"));
    std::filesystem::remove(path);
  }

  void oversizedFileIsRefusedBeforeReading() {
    // A sparse 65 MiB file (no disk, no reading): refused by its size.
    const std::string path = (std::filesystem::temp_directory_path() / ("hostile-big-" + std::to_string(::getpid()) + ".json")).string();
    { std::ofstream create(path, std::ios::binary); }
    std::filesystem::resize_file(path, std::uintmax_t{65} << 20);
    const QString message = refusal(loadSceneFile(path));
    std::filesystem::remove(path);
    QVERIFY2(message.contains("larger than any scene file (limit 67108864)"), qPrintable(message));
  }

  void tooManyValuesAreRefusedWhileParsing() {
    // 8 000 001 zeros under an unknown key (16 MB of text): refused at the count, with the place.
    std::string zeros = "[0";
    zeros.reserve(16'000'010);
    for (int k = 1; k <= 8'000'000; ++k) zeros += ",0";
    zeros += "]";
    const QString message = refusal(parseScene(withMember("padding", zeros)));
    QVERIFY2(message.startsWith("/padding/"), qPrintable(message));
    QVERIFY2(message.contains(": more than 8000000 JSON values"), qPrintable(message));
  }

  void magnitudesBeyondPhysicalBoundsAreRefused_data() {
    QTest::addColumn<QString>("document");
    QTest::addColumn<QString>("message");
    using Edit = std::function<void(Json&)>;
    auto row = [](const char* name, const char* message, const Edit& edit) {
      Json document = goodDocument();
      edit(document);
      QTest::newRow(name) << QString::fromStdString(document.dump()) << message;
    };
    row("link length 1e-200", "/arm/link_length: must be between 1e-06 and 10000 m (got 1e-200)",
        [](Json& d) { d["arm"]["link_length"] = 1e-200; });
    row("link length 1e300", "/arm/link_length: must be between 1e-06 and 10000 m (got 1e+300)",
        [](Json& d) { d["arm"]["link_length"] = 1e300; });
    row("arm longer than 10 km", "/arm/link_length: the arm is 20000 m long, longer than 10000 m", [](Json& d) {
      d["arm"]["links"] = 4;
      d["arm"]["link_length"] = 5000.0;
    });
    row("mass 1e-300 (inertia would be 0)", "/arm/link_mass: must be between", [](Json& d) { d["arm"]["link_mass"] = 1e-300; });
    row("inertia 1e-300", "/arm/inertia: must be between", [](Json& d) { d["arm"]["inertia"] = 1e-300; });
    row("waypoint 1e155", "/path/waypoints/1/0: must be between -1000 and 1000 rad (got 1e+155)",
        [](Json& d) { d["path"]["waypoints"][1][0] = 1e155; });
    row("waypoint alpha0 -1e300", "/path/waypoints/0/2: must be between -1000 and 1000 rad",
        [](Json& d) { d["path"]["waypoints"][0][2] = -1e300; });
    row("obstacle at 1e300", "/obstacles/0/center/0: must be between -10000 and 10000 m",
        [](Json& d) { d["obstacles"][0]["center"][0] = 1e300; });
    row("radius 1e300", "/obstacles/0/radius: must be between", [](Json& d) { d["obstacles"][0]["radius"] = 1e300; });
    row("base at 1e300", "/arm/base/1: must be between", [](Json& d) { d["arm"]["base"] = {0.0, 1e300}; });
    row("gravity 1e300", "/arm/gravity: must be between 0 and 1000 m/s^2", [](Json& d) { d["arm"]["gravity"] = 1e300; });
    row("kp 1e300", "/controller/kp: must be between 0 and 1e+09 (got 1e+300)", [](Json& d) { d["controller"] = {{"kp", 1e300}}; });
    row("mass scale 1e-300", "/plant_model/mass_scale: must be between", [](Json& d) { d["plant_model"] = {{"mass_scale", 1e-300}}; });
    row("box angle 1e300", "/obstacles/0/angle: must be between -1000 and 1000 rad", [](Json& d) {
      d["obstacles"][0] = Json::parse(R"({"type": "box", "center": [0.5, 0.5], "size": [0.1, 0.1], "angle": 1e300})");
    });
    row("10001 obstacles", "/obstacles: at most 10000 entries (got 10001)", [](Json& d) {
      Json obstacles = Json::array();
      for (int k = 0; k < 10001; ++k) obstacles.push_back(d["obstacles"][0]);
      d["obstacles"] = obstacles;
    });
  }
  void magnitudesBeyondPhysicalBoundsAreRefused() {
    QFETCH(QString, document);
    QFETCH(QString, message);
    const QString got = refusal(parseScene(document.toStdString()));
    QVERIFY2(got.startsWith(message), qPrintable(got));
  }

  void whatValidationAcceptsBuildsTheModels() {
    // The smallest accepted link (1 µm, 1 mg) still has a positive inertia: run's ArmModel
    // never refuses what validate passed.
    Json document = goodDocument();
    document["arm"]["link_length"] = kMinSceneLength;
    document["arm"]["link_mass"] = kMinLinkMass;
    document["plant_model"] = {{"mass_scale", 1.0 / kMaxMassScale}};
    const auto scene = parseScene(document.dump());
    QVERIFY2(scene.ok(), qPrintable(refusal(scene)));
    QVERIFY(scene->armModel().ok());
    QVERIFY(scene->plantArmModel().ok());
  }
};

QTEST_APPLESS_MAIN(TestSceneHostile)
#include "test_scene_hostile.moc"
