// SPDX-License-Identifier: GPL-3.0-or-later
#include <QtTest>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <sys/resource.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "posturelab/kinematics/forward_kinematics.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/io/scene_json.hpp"

using namespace posturelab;
using Json = nlohmann::ordered_json;

namespace {

/// Required clearance between a link's edge and an obstacle in the example scenes [m].
constexpr double kSceneClearance = 0.01;
/// Path samples for the clearance check.
constexpr int kClearanceSamples = 2001;

Json goodDocument() {
  return Json::parse(R"({
    "format": "posturelab-scene", "version": 1, "name": "test",
    "arm": {"links": 4, "link_length": 0.1, "link_mass": 0.2, "inertia": "uniform-beam",
            "base": [0.0, 0.0], "gravity": 0.0},
    "path": {"waypoints": [[0, 0, 0], [0.2, 0.1, 0.3], [0.4, -0.1, 0.5]], "interpolation": "cubic-spline"},
    "timing": {"profile": "bang-bang", "duration": 8.0},
    "controller": {"type": "feedforward", "kp": 4.0, "kv": 0.02},
    "simulation": {"dt": 0.005, "integrator": "euler", "plant": "rigid"},
    "obstacles": [{"type": "circle", "center": [0.3, 0.25], "radius": 0.05},
                  {"type": "box", "center": [0.5, -0.2], "size": [0.1, 0.06], "angle": 0.3},
                  {"type": "polygon", "points": [[0.6, 0.1], [0.7, 0.1], [0.65, 0.2]]}]
  })");
}

Json perLinkArm() {
  return Json::parse(R"([{"length": 0.1, "mass": 0.2}, {"length": 0.12, "mass": 0.25, "inertia": 0.001},
                         {"length": 0.08, "mass": 0.1, "com_offset": 0.03, "friction": 0.01},
                         {"length": 0.1, "mass": 0.2, "inertia": "uniform-beam"}])");
}

std::string readFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
}

/// Every value of `given` appears in `saved` with the identical value (doubles bit for bit).
bool keptIn(const Json& given, const Json& saved, std::string& where) {
  if (given.is_object()) {
    if (!saved.is_object()) return false;
    for (const auto& [key, value] : given.items()) {
      if (!saved.contains(key)) {
        where += "/" + key + " missing";
        return false;
      }
      where += "/" + key;
      if (!keptIn(value, saved[key], where)) return false;
      where.resize(where.size() - key.size() - 1);
    }
    return true;
  }
  if (given.is_array()) {
    if (!saved.is_array() || saved.size() != given.size()) return false;
    for (std::size_t k = 0; k < given.size(); ++k)
      if (!keptIn(given[k], saved[k], where)) return false;
    return true;
  }
  if (given.is_number()) {
    if (!saved.is_number()) return false;
    const double a = given.get<double>(), b = saved.get<double>();
    return std::memcmp(&a, &b, sizeof a) == 0;
  }
  return given == saved;
}

/// Distance from point p to segment [s, e] [m].
double pointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& s, const Eigen::Vector2d& e) {
  const Eigen::Vector2d v = e - s;
  const double t = std::clamp((p - s).dot(v) / v.squaredNorm(), 0.0, 1.0);
  return (s + t * v - p).norm();
}

/// Distance from segment [a, b] to segment [c, d] [m] (0 if they cross).
double segmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
  };
  if (cross(c, d, a) * cross(c, d, b) < 0 && cross(a, b, c) * cross(a, b, d) < 0) return 0.0;
  return std::min({pointSegment(a, c, d), pointSegment(b, c, d), pointSegment(c, a, b), pointSegment(d, a, b)});
}

bool insidePolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

/// Distance from the link centre line [a, b] to an obstacle [m] (0 if it touches).
double obstacleDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Obstacle& obstacle) {
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape))
    return std::max(0.0, pointSegment(circle->center, a, b) - circle->radius);
  std::vector<Eigen::Vector2d> polygon;
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
    const Eigen::Rotation2Dd rotation(box->angle);
    for (const auto& corner : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)})
      polygon.push_back(box->center + rotation * corner.cwiseProduct(box->size / 2));
  } else {
    polygon = std::get<PolygonObstacle>(obstacle.shape).points;
  }
  if (insidePolygon(a, polygon) || insidePolygon(b, polygon)) return 0.0;
  double distance = 1e300;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    distance = std::min(distance, segmentDistance(a, b, polygon[i], polygon[(i + 1) % polygon.size()]));
  return distance;
}

/// Smallest distance over the densely sampled path between any link centre line and any obstacle [m].
double minimumClearance(const Scene& scene) {
  const PostureJacobian map(scene.linkLengths());
  const PosturePath path(scene.path.waypoints, scene.path.interpolation);
  Eigen::Matrix2Xd joints;
  double smallest = 1e300;
  for (int s = 0; s < kClearanceSamples; ++s) {
    const Eigen::VectorXd q = map.jointAngles(path.eta(s / double(kClearanceSamples - 1)));
    jointPositions(map.linkLengths(), q, scene.arm.base, joints);
    for (const auto& obstacle : scene.obstacles)
      for (int i = 0; i < scene.links(); ++i)
        smallest = std::min(smallest, obstacleDistance(joints.col(i), joints.col(i + 1), obstacle));
  }
  return smallest;
}

QStringList sceneFiles() {
  QStringList files;
  for (const auto& entry : std::filesystem::directory_iterator(POSTURELAB_SCENES_DIR))
    if (entry.path().extension() == ".json") files << QString::fromStdString(entry.path().string());
  files.sort();
  return files;
}

}  // namespace

class TestSceneJson : public QObject {
  Q_OBJECT
 private slots:
  void refusesBadDocuments_data() {
    QTest::addColumn<QString>("document");
    QTest::addColumn<QString>("pointer");
    QTest::addColumn<QString>("reason");
    using Edit = std::function<void(Json&)>;
    auto row = [](const char* name, const char* pointer, const char* reason, const Edit& edit) {
      Json document = goodDocument();
      edit(document);
      QTest::newRow(name) << QString::fromStdString(document.dump()) << pointer << reason;
    };
    row("format missing", "/format", "missing", [](Json& d) { d.erase("format"); });
    row("format wrong", "/format", "unsupported format", [](Json& d) { d["format"] = "other-scene"; });
    row("version missing", "/version", "missing", [](Json& d) { d.erase("version"); });
    row("version 2", "/version", "unsupported version 2", [](Json& d) { d["version"] = 2; });
    row("version string", "/version", "unsupported version", [](Json& d) { d["version"] = "1"; });
    row("name not string", "/name", "expected a string", [](Json& d) { d["name"] = 5; });
    row("arm missing", "/arm", "missing", [](Json& d) { d.erase("arm"); });
    row("arm array", "/arm", "expected an object", [](Json& d) { d["arm"] = Json::array(); });
    row("links missing", "/arm/links", "missing", [](Json& d) { d["arm"].erase("links"); });
    row("links zero", "/arm/links", "between 1 and 100000", [](Json& d) { d["arm"]["links"] = 0; });
    row("links negative", "/arm/links", "between 1 and 100000", [](Json& d) { d["arm"]["links"] = -3; });
    row("links too many", "/arm/links", "between 1 and 100000", [](Json& d) { d["arm"]["links"] = 100001; });
    row("links 1e8", "/arm/links", "between 1 and 100000", [](Json& d) { d["arm"]["links"] = 100000000; });
    row("links huge", "/arm/links", "out of range", [](Json& d) { d["arm"]["links"] = 18446744073709551615ull; });
    row("links fraction", "/arm/links", "whole number", [](Json& d) { d["arm"]["links"] = 2.5; });
    row("links string", "/arm/links", "whole number", [](Json& d) { d["arm"]["links"] = "ten"; });
    row("link_length missing", "/arm/link_length", "missing", [](Json& d) { d["arm"].erase("link_length"); });
    row("link_length negative", "/arm/link_length", "> 0", [](Json& d) { d["arm"]["link_length"] = -0.1; });
    row("link_mass missing", "/arm/link_mass", "missing", [](Json& d) { d["arm"].erase("link_mass"); });
    row("link_mass string", "/arm/link_mass", "expected a number", [](Json& d) { d["arm"]["link_mass"] = "heavy"; });
    row("link_mass zero", "/arm/link_mass", "> 0", [](Json& d) { d["arm"]["link_mass"] = 0; });
    row("inertia name", "/arm/inertia", "uniform-beam", [](Json& d) { d["arm"]["inertia"] = "solid"; });
    row("inertia negative", "/arm/inertia", "> 0", [](Json& d) { d["arm"]["inertia"] = -1e-3; });
    row("gravity negative", "/arm/gravity", ">= 0", [](Json& d) { d["arm"]["gravity"] = -9.81; });
    row("base short", "/arm/base", "expected 2 numbers, got 1", [](Json& d) { d["arm"]["base"] = {0.0}; });
    row("width zero", "/arm/width", "> 0", [](Json& d) { d["arm"]["width"] = 0.0; });
    row("per-link empty", "/arm/links", "at least one link", [](Json& d) {
      d["arm"] = Json::parse(R"({"links": []})");
    });
    row("per-link mass missing", "/arm/links/0/mass", "missing", [](Json& d) {
      d["arm"] = Json::parse(R"({"links": [{"length": 0.1}]})");
    });
    row("per-link length negative", "/arm/links/1/length", "> 0", [](Json& d) {
      d["arm"] = {{"links", perLinkArm()}};
      d["arm"]["links"][1]["length"] = -1;
    });
    row("per-link com outside", "/arm/links/2/com_offset", "[0, length", [](Json& d) {
      d["arm"] = {{"links", perLinkArm()}};
      d["arm"]["links"][2]["com_offset"] = 0.5;
    });
    row("per-link entry not object", "/arm/links/3", "expected an object", [](Json& d) {
      d["arm"] = {{"links", perLinkArm()}};
      d["arm"]["links"][3] = 0.1;
    });
    row("per-link and link_length", "/arm/link_length", "not allowed", [](Json& d) {
      d["arm"] = {{"links", perLinkArm()}, {"link_length", 0.1}};
    });
    row("path missing", "/path", "missing", [](Json& d) { d.erase("path"); });
    row("waypoints missing", "/path/waypoints", "missing", [](Json& d) { d["path"].erase("waypoints"); });
    row("waypoints not array", "/path/waypoints", "expected an array", [](Json& d) { d["path"]["waypoints"] = 3; });
    row("one waypoint", "/path/waypoints", "at least 2 waypoints", [](Json& d) {
      d["path"]["waypoints"] = Json::parse("[[0, 0, 0]]");
    });
    row("waypoint of two", "/path/waypoints/2", "expected 3 numbers, got 2", [](Json& d) {
      d["path"]["waypoints"][2] = {0.1, 0.2};
    });
    row("waypoint of four", "/path/waypoints/1", "expected 3 numbers, got 4", [](Json& d) {
      d["path"]["waypoints"][1] = {0.1, 0.2, 0.3, 0.4};
    });
    row("waypoint entry string", "/path/waypoints/1/0", "expected a number", [](Json& d) {
      d["path"]["waypoints"][1][0] = "a";
    });
    row("duplicate waypoints", "/path/waypoints/2", "same posture as waypoint 1", [](Json& d) {
      d["path"]["waypoints"][2] = d["path"]["waypoints"][1];
    });
    row("interpolation", "/path/interpolation", "(accepted: cubic-spline, linear)", [](Json& d) {
      d["path"]["interpolation"] = "bezier";
    });
    row("profile", "/timing/profile", "(accepted: bang-bang, trapezoidal, quintic, time-optimal)", [](Json& d) {
      d["timing"]["profile"] = "sine";
    });
    row("duration zero", "/timing/duration", "> 0", [](Json& d) { d["timing"]["duration"] = 0; });
    row("accel fraction", "/timing/accel_fraction", "(0, 0.5]", [](Json& d) { d["timing"]["accel_fraction"] = 0.7; });
    row("controller", "/controller/type", "(accepted: feedforward, pd, open-loop, computed-torque)", [](Json& d) {
      d["controller"]["type"] = "lqr";
    });
    row("kp negative", "/controller/kp", ">= 0", [](Json& d) { d["controller"]["kp"] = -1.0; });
    row("kp boolean", "/controller/kp", "expected a number or an array", [](Json& d) { d["controller"]["kp"] = true; });
    row("kv wrong length", "/controller/kv", "expected 4 numbers (one per link), got 3", [](Json& d) {
      d["controller"]["kv"] = {0.1, 0.1, 0.1};
    });
    row("kp entry negative", "/controller/kp/3", ">= 0", [](Json& d) { d["controller"]["kp"] = {1.0, 2.0, 3.0, -4.0}; });
    row("dt zero", "/simulation/dt", "> 0", [](Json& d) { d["simulation"]["dt"] = 0.0; });
    row("dt above duration", "/simulation/dt", "<= the duration", [](Json& d) { d["simulation"]["dt"] = 9.0; });
    row("dt tiny", "/simulation/dt", "steps", [](Json& d) { d["simulation"]["dt"] = 1e-9; });
    row("integrator", "/simulation/integrator", "(accepted: euler, semi-implicit-euler, rk4)", [](Json& d) {
      d["simulation"]["integrator"] = "verlet";
    });
    row("plant", "/simulation/plant", "(accepted: rigid, box2d)", [](Json& d) { d["simulation"]["plant"] = "ode"; });
    row("substeps zero", "/simulation/substeps", "between 1 and", [](Json& d) { d["simulation"]["substeps"] = 0; });
    row("substeps fraction", "/simulation/substeps", "expected an integer", [](Json& d) { d["simulation"]["substeps"] = 1.5; });
    row("mass scale", "/plant_model/mass_scale", "> 0", [](Json& d) { d["plant_model"] = {{"mass_scale", 0.0}}; });
    row("tip payload", "/plant_model/tip_payload", ">= 0", [](Json& d) { d["plant_model"] = {{"tip_payload", -1.0}}; });
    row("obstacles not array", "/obstacles", "expected an array", [](Json& d) { d["obstacles"] = Json::object(); });
    row("obstacle type", "/obstacles/0/type", "(accepted: circle, box, polygon)", [](Json& d) {
      d["obstacles"][0]["type"] = "star";
    });
    row("obstacle type missing", "/obstacles/1/type", "missing", [](Json& d) { d["obstacles"][1].erase("type"); });
    row("circle center missing", "/obstacles/0/center", "missing", [](Json& d) { d["obstacles"][0].erase("center"); });
    row("circle radius zero", "/obstacles/0/radius", "> 0", [](Json& d) { d["obstacles"][0]["radius"] = 0.0; });
    row("box size zero", "/obstacles/1/size/1", "> 0", [](Json& d) { d["obstacles"][1]["size"] = {0.1, 0.0}; });
    row("box size short", "/obstacles/1/size", "expected 2 numbers, got 3", [](Json& d) {
      d["obstacles"][1]["size"] = {0.1, 0.1, 0.1};
    });
    row("polygon two points", "/obstacles/2/points", "at least 3 points", [](Json& d) {
      d["obstacles"][2]["points"] = Json::parse("[[0, 0], [1, 0]]");
    });
    row("polygon collinear", "/obstacles/2/points", "overlap", [](Json& d) {
      d["obstacles"][2]["points"] = Json::parse("[[0, 0], [1, 0], [2, 0]]");
    });
    row("polygon zero area", "/obstacles/2/points", "zero area", [](Json& d) {
      d["obstacles"][2]["points"] = Json::parse("[[0, 0], [1, 1e-14], [2, 0], [1, 1e-13]]");
    });
    row("polygon bow tie", "/obstacles/2/points", "self-intersecting", [](Json& d) {
      d["obstacles"][2]["points"] = Json::parse("[[0, 0], [1, 1], [1, 0], [0, 1]]");
    });
    row("polygon repeated point", "/obstacles/2/points/1", "repeats", [](Json& d) {
      d["obstacles"][2]["points"] = Json::parse("[[0, 0], [0, 0], [1, 0], [0, 1]]");
    });
    row("document array", "(document)", "expected an object", [](Json& d) { d = Json::array({1, 2}); });
    row("torque limit zero", "/arm/torque_limit", "> 0", [](Json& d) { d["arm"]["torque_limit"] = 0.0; });
    row("torque limit negative entry", "/arm/torque_limit/2", "> 0",
        [](Json& d) { d["arm"]["torque_limit"] = Json::parse("[1, 1, -1, 1]"); });
    row("torque limit wrong length", "/arm/torque_limit", "expected 4 numbers",
        [](Json& d) { d["arm"]["torque_limit"] = Json::parse("[1, 1]"); });
    row("torque limit string", "/arm/torque_limit", "expected a number", [](Json& d) { d["arm"]["torque_limit"] = "8"; });
    row("speed limit zero", "/arm/speed_limit/0", "> 0",
        [](Json& d) { d["arm"]["speed_limit"] = Json::parse("[0, 1, 1, 1]"); });
    row("torque fraction above 1", "/timing/torque_fraction", "(0, 1]", [](Json& d) {
      d["arm"]["torque_limit"] = 8.0;
      d["timing"] = {{"profile", "time-optimal"}, {"torque_fraction", 1.5}};
    });
    row("time-optimal without limits", "/timing/profile", "needs /arm/torque_limit",
        [](Json& d) { d["timing"] = {{"profile", "time-optimal"}}; });
    // the file's duration (100 s) admits dt = 50 s, the retimed one (a few seconds) does not
    row("dt longer than the retimed duration", "/simulation/dt", "the retimed duration of this time-optimal path",
        [](Json& d) {
          d["arm"]["torque_limit"] = 8.0;
          d["timing"] = {{"profile", "time-optimal"}, {"torque_fraction", 0.8}, {"duration", 100.0}};
          d["simulation"]["dt"] = 50.0;
        });
    row("time-optimal against gravity", "/arm/torque_limit", "to hold the arm against gravity", [](Json& d) {
      d["arm"]["gravity"] = 9.81;
      d["arm"]["torque_limit"] = 1e-6;
      d["timing"] = {{"profile", "time-optimal"}, {"torque_fraction", 0.8}};
    });
  }

  void refusesBadDocuments() {
    QFETCH(QString, document);
    QFETCH(QString, pointer);
    QFETCH(QString, reason);
    const auto scene = parseScene(document.toStdString());
    QVERIFY(!scene.ok());
    const QString message = QString::fromStdString(scene.error());
    QVERIFY2(message.startsWith(pointer + ": "), qPrintable(message));
    QVERIFY2(message.contains(reason), qPrintable(message));
    QVERIFY2(!message.contains('\n'), qPrintable(message));
  }

  void goodDocumentIsAccepted() {
    const auto scene = parseScene(goodDocument().dump());
    QVERIFY2(scene.ok(), scene.error().c_str());
    QCOMPARE(scene->links(), 4);
    QCOMPARE(scene->obstacles.size(), std::size_t{3});
  }

  void malformedJsonNamesLineAndColumn() {
    const auto broken = parseScene("{\n  \"format\": \"posturelab-scene\",\n  \"version\" 1\n}");
    QVERIFY(!broken.ok());
    QVERIFY2(QString::fromStdString(broken.error()).contains("line 3, column"), broken.error().c_str());
    const auto overflow = parseScene("{\"format\": \"posturelab-scene\",\n \"version\": 1e400}");
    QVERIFY(!overflow.ok());
    QVERIFY2(QString::fromStdString(overflow.error()).contains("line 2, column 13"), overflow.error().c_str());
    const auto empty = parseScene("");
    QVERIFY(!empty.ok());
    QVERIFY2(QString::fromStdString(empty.error()).contains("line 1, column"), empty.error().c_str());
  }

  void defaults() {
    const auto scene = parseScene(R"({"format": "posturelab-scene", "version": 1,
        "arm": {"links": 10, "link_length": 0.08, "link_mass": 0.3},
        "path": {"waypoints": [[0, 0, 0], [0.6, -0.3, 0.5]]}})");
    QVERIFY2(scene.ok(), scene.error().c_str());
    const Scene& s = *scene;
    QCOMPARE(s.name, std::string());
    QVERIFY(!s.arm.definition.links[3].inertia);
    QCOMPARE_EQ(s.arm.definition.gravity, 0.0);
    QVERIFY(s.arm.base == Eigen::Vector2d::Zero());
    QCOMPARE(s.arm.effectiveWidth(), 0.02);
    QVERIFY(s.path.interpolation == PathInterpolation::CubicSpline);
    QVERIFY(s.timing.profile == TimingProfile::BangBang);
    QCOMPARE(s.timing.duration, 8.0);
    QCOMPARE(s.timing.accelFraction, 0.25);
    QVERIFY(s.controller.type == ControllerType::Feedforward);
    const auto gains = s.controllerSettings();
    QVERIFY(gains.ok());
    QVERIFY(gains->kp.size() == 10 && (gains->kp.array() == 4.0).all());
    QVERIFY(gains->kv.size() == 10 && (gains->kv.array() == 0.02).all());
    QCOMPARE(s.simulation.dt, 0.005);
    QVERIFY(s.simulation.integrator == IntegratorType::Euler);
    QVERIFY(s.simulation.plant == PlantType::Rigid);
    QCOMPARE(s.simulation.substeps, 1);
    QCOMPARE(s.plantModel.massScale, 1.0);
    QCOMPARE_EQ(s.plantModel.tipPayload, 0.0);
    QVERIFY(s.obstacles.empty());
    const auto model = s.armModel();
    QVERIFY(model.ok());
    QCOMPARE(model->inertias()[0], 0.3 * 0.08 * 0.08 / 12.0);
  }

  void paperDefaultsIsThePaperFile() {
    const auto loaded = loadSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
    QVERIFY2(loaded.ok(), loaded.error().c_str());
    const Scene paper = Scene::paperDefaults();
    QVERIFY(*loaded == paper);
    QCOMPARE(paper.links(), 10);
    QCOMPARE(paper.linkLengths().sum(), 10 * 0.08);
    QCOMPARE(paper.timing.duration, 8.0);
    QCOMPARE(paper.simulation.dt, 0.005);
    QVERIFY(std::get<double>(paper.controller.kp) == 4.0 && std::get<double>(paper.controller.kv) == 0.02);
    QVERIFY(validateScene(paper).ok());
  }

  void allScenesLoadAndKeepClear_data() {
    QTest::addColumn<QString>("file");
    for (const QString& file : sceneFiles()) QTest::newRow(qPrintable(QFileInfo(file).fileName())) << file;
  }

  void allScenesLoadAndKeepClear() {
    QFETCH(QString, file);
    const auto scene = loadSceneFile(file.toStdString());
    QVERIFY2(scene.ok(), scene.error().c_str());
    QVERIFY(scene->armModel().ok());
    QVERIFY(scene->controllerSettings().ok());
    // The example paths keep every link at least 1 cm (edge to edge) from every obstacle.
    const double clearance = minimumClearance(*scene);
    qInfo("%s: smallest distance link centre line to obstacle %.4f m", qPrintable(file), clearance);
    QVERIFY2(clearance > scene->arm.effectiveWidth() / 2 + kSceneClearance, qPrintable(QString::number(clearance)));
    // Round trip: save(load(text)) keeps every value bit for bit, load(save(scene)) is equal.
    const std::string saved = sceneToJson(*scene);
    std::string where;
    QVERIFY2(keptIn(Json::parse(readFile(file.toStdString())), Json::parse(saved), where), where.c_str());
    const auto again = parseScene(saved);
    QVERIFY2(again.ok(), again.error().c_str());
    QVERIFY(*again == *scene);
    QCOMPARE(sceneToJson(*again), saved);
  }

  void roundTripIsExact() {
    Json document = goodDocument();
    document["x-editor"] = Json::parse(R"({"zoom": 1.25, "layers": [1, "two", null, true]})");
    document["arm"] = {{"links", perLinkArm()}, {"base", {0.1, -0.30000000000000004}}, {"gravity", 9.81},
                       {"width", 0.015}, {"colour", "#336699"}};
    document["arm"]["links"][1]["x-tag"] = "elbow";
    document["path"]["waypoints"] = Json::parse("[[0, 0, 0], [0.1, 0.2, 0.30000000000000004], [1e-300, 5e-324, -0.0], [0.7, 0.8, 0.9]]");
    document["path"]["note"] = "kept";
    document["timing"] = {{"profile", "trapezoidal"}, {"duration", 7.000000000000001}, {"accel_fraction", 0.2}, {"x", 1}};
    document["controller"] = {{"type", "computed-torque"}, {"kp", {100.0, 99.99999999999999, 1e-7, 3.0}},
                              {"kv", 20.0}, {"x-comment", "critically damped"}};
    document["simulation"] = {{"dt", 0.001}, {"integrator", "rk4"}, {"plant", "box2d"}, {"substeps", 4},
                              {"box2d_velocity_iterations", 100}};
    document["plant_model"] = {{"mass_scale", 1.1}, {"tip_payload", 0.05}, {"x", "y"}};
    document["obstacles"][0]["name"] = "disc";
    document["obstacles"][1]["x-colour"] = "red";
    const std::string text = document.dump(2);
    const auto first = parseSceneFile(text);
    QVERIFY2(first.ok(), first.error().c_str());
    QVERIFY(first->form.links == LinksForm::PerLink);
    QCOMPARE(first->extras.arm.members.size(), std::size_t{1});
    QCOMPARE(first->extras.obstacles.size(), std::size_t{1});
    QVERIFY(first->extras.obstacle(first->scene.obstacles[1].id) != nullptr);
    QVERIFY(std::holds_alternative<std::vector<double>>(first->scene.controller.kp));
    const std::string saved = sceneToJson(*first);
    std::string where;
    QVERIFY2(keptIn(document, Json::parse(saved), where), where.c_str());
    const auto second = parseSceneFile(saved);
    QVERIFY2(second.ok(), second.error().c_str());
    QVERIFY(*second == *first);
    QCOMPARE(sceneToJson(*second), saved);
    // The Scene alone carries none of them: written bare, the unknown keys are gone.
    QVERIFY(second->scene == *parseScene(saved));
    QVERIFY(!Json::parse(sceneToJson(second->scene)).contains("x-editor"));
    QVERIFY(!Json::parse(sceneToJson(second->scene))["obstacles"][1].contains("x-colour"));
    // The per-link form stays per-link, the uniform form stays a count.
    QVERIFY(Json::parse(saved)["arm"]["links"].is_array());
    QVERIFY(Json::parse(sceneToJson(Scene::paperDefaults()))["arm"]["links"].is_number_integer());
    // A changed value is noticed by the equality (the test above cannot pass trivially).
    Scene changed = second->scene;
    changed.path.waypoints[2][1] = 0.0;
    QVERIFY(!(changed == second->scene));
  }

  void motorKeysRoundTrip() {
    // torque_limit and speed_limit as a number and per joint, the time-optimal profile with its
    // fraction: read, written back, read again to the same scene; the duration is the retimed T.
    Json document = goodDocument();
    document["arm"]["torque_limit"] = Json::parse("[2, 1.5, 1, 0.30000000000000004]");
    document["arm"]["speed_limit"] = 3.0;
    document["timing"] = {{"profile", "time-optimal"}, {"torque_fraction", 0.8}, {"duration", 123.0}};
    const auto first = parseSceneFile(document.dump());
    QVERIFY2(first.ok(), first.error().c_str());
    QVERIFY(first->scene.timing.profile == TimingProfile::TimeOptimal);
    QCOMPARE(first->scene.timing.torqueFraction, 0.8);
    QVERIFY(first->scene.arm.torqueLimit && std::holds_alternative<std::vector<double>>(*first->scene.arm.torqueLimit));
    QVERIFY(first->scene.arm.speedLimit && std::get<double>(*first->scene.arm.speedLimit) == 3.0);
    QVERIFY(first->scene.timing.duration != 123.0 && first->scene.timing.duration > 0.0);
    const std::string saved = sceneToJson(*first);
    const Json written = Json::parse(saved);
    QCOMPARE(written["arm"]["torque_limit"], document["arm"]["torque_limit"]);
    QCOMPARE(written["arm"]["speed_limit"], document["arm"]["speed_limit"]);
    QCOMPARE(written["timing"]["torque_fraction"], Json(0.8));
    const auto second = parseSceneFile(saved);
    QVERIFY2(second.ok(), second.error().c_str());
    QVERIFY(*second == *first);
    QCOMPARE(sceneToJson(*second), saved);
    // A scene without the keys writes none of them.
    const Json plain = Json::parse(sceneToJson(Scene::paperDefaults()));
    QVERIFY(!plain["arm"].contains("torque_limit") && !plain["arm"].contains("speed_limit"));
    QVERIFY(!plain["timing"].contains("torque_fraction"));
  }

  void obstacleKeysFollowTheirObstacle() {
    Json document = goodDocument();
    document["obstacles"] = Json::parse(R"([
      {"type": "circle", "center": [0.3, 0.4], "radius": 0.05, "x-colour": "red"},
      {"type": "circle", "center": [0.6, 0.4], "radius": 0.05},
      {"type": "box", "center": [0.5, -0.2], "size": [0.1, 0.06], "x-colour": "blue", "x-layer": 2}])");
    auto file = parseSceneFile(document.dump());
    QVERIFY2(file.ok(), file.error().c_str());
    auto& obstacles = file->scene.obstacles;
    QCOMPARE(obstacles.size(), std::size_t{3});
    QVERIFY(obstacles[0].id == ObstacleId{1} && obstacles[2].id == ObstacleId{3});
    // Delete the red disc, move the box in front of the other disc, edit the box.
    obstacles.erase(obstacles.begin());
    std::swap(obstacles[0], obstacles[1]);
    std::get<BoxObstacle>(obstacles[0].shape).center.x() = 0.45;
    const Json saved = Json::parse(sceneToJson(*file));
    QCOMPARE(saved["obstacles"].size(), std::size_t{2});
    QCOMPARE(saved["obstacles"][0]["type"], Json("box"));
    QCOMPARE(saved["obstacles"][0]["center"][0], Json(0.45));
    QCOMPARE(saved["obstacles"][0]["x-colour"], Json("blue"));
    QCOMPARE(saved["obstacles"][0]["x-layer"], Json(2));
    QCOMPARE(saved["obstacles"][1].size(), std::size_t{3});  // the plain disc: type, center, radius
    QVERIFY(saved.dump().find("red") == std::string::npos);
    // A new obstacle has no id and so no keys.
    obstacles.push_back(Obstacle{CircleObstacle{}, "new"});
    QVERIFY(!Json::parse(sceneToJson(*file))["obstacles"][2].contains("x-colour"));
  }

  void editedUniformArmIsWrittenPerLink() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links[4].mass = 0.5;
    const auto again = parseScene(sceneToJson(scene));
    QVERIFY2(again.ok(), again.error().c_str());
    QCOMPARE(again->arm.definition.links[4].mass, 0.5);
    QCOMPARE(again->arm.definition.links[3].mass, 0.3);
  }

  void validationNamesPerLinkPointersForEditedScenes() {
    Scene scene = Scene::paperDefaults();
    scene.arm.definition.links[4].mass = -1.0;
    const auto valid = validateSceneFile(scene);
    QVERIFY(!valid.ok());
    QVERIFY2(QString::fromStdString(valid.error()).startsWith("/arm/links/4/mass: "), valid.error().c_str());
  }

  void plantModelMovesMassToTheTip() {
    Scene scene = Scene::paperDefaults();
    scene.plantModel.massScale = 1.2;
    scene.plantModel.tipPayload = 0.1;
    const auto model = scene.armModel();
    const auto plant = scene.plantArmModel();
    QVERIFY(model.ok() && plant.ok());
    const int n = scene.links();
    const double L = 0.08, m = 0.3 * 1.2, p = 0.1;
    for (int i = 0; i + 1 < n; ++i) {
      QCOMPARE(plant->masses()[i], m);
      QVERIFY(std::abs(plant->inertias()[i] - 1.2 * model->inertias()[i]) < 1e-18);
    }
    // The last link: total mass, first moment and inertia about its joint of link + point mass.
    QVERIFY(std::abs(plant->masses()[n - 1] - (m + p)) < 1e-15);
    QVERIFY(std::abs(plant->masses()[n - 1] * plant->comOffsets()[n - 1] - (m * L / 2 + p * L)) < 1e-15);
    const double aboutJoint = plant->inertias()[n - 1] + plant->masses()[n - 1] * std::pow(plant->comOffsets()[n - 1], 2);
    QVERIFY(std::abs(aboutJoint - (m * L * L / 3 + p * L * L)) < 1e-15);
  }

  void gainArraysResolvePerJoint() {
    Scene scene = Scene::paperDefaults();
    scene.controller.kp = std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    const auto gains = scene.controllerSettings();
    QVERIFY(gains.ok());
    QCOMPARE(gains->kp[6], 7.0);
    scene.controller.kv = std::vector<double>{1, 2};
    const auto wrong = scene.controllerSettings();
    QVERIFY(!wrong.ok());
    QVERIFY2(QString::fromStdString(wrong.error()).startsWith("kv: "), wrong.error().c_str());
  }

  void saveWritesAndLoads() {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "posturelab-test-scene-save";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const std::string path = (folder / "scene.plab.json").string();
    const Scene scene = Scene::paperDefaults();
    const auto saved = saveSceneFile(scene, path);
    QVERIFY2(saved.ok(), saved.error().c_str());
    const auto loaded = loadSceneFile(path);
    QVERIFY2(loaded.ok(), loaded.error().c_str());
    QVERIFY(*loaded == scene);
    QCOMPARE(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1L);
    std::filesystem::remove_all(folder);
  }

  void failedSaveLeavesTheOldFileIntact() {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "posturelab-test-scene-atomic";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const std::string path = (folder / "scene.plab.json").string();
    const std::string old = "{\"old\": true}\n";
    writeFile(path, old);
    // Writes beyond 64 bytes fail with EFBIG (tests run as root, so permissions would not stop them).
    const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit previous{};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &previous), 0);
    rlimit small = previous;
    small.rlim_cur = 64;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    const auto result = saveSceneFile(Scene::paperDefaults(), path);
    setrlimit(RLIMIT_FSIZE, &previous);
    std::signal(SIGXFSZ, previousHandler);
    QVERIFY(!result.ok());
    QVERIFY2(QString::fromStdString(result.error()).contains("not changed"), result.error().c_str());
    QCOMPARE(readFile(path), old);
    // No temporary file is left behind.
    QCOMPARE(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1L);
    // Into a folder that does not exist: refused, nothing created.
    const auto nowhere = saveSceneFile(Scene::paperDefaults(), (folder / "missing" / "x.json").string());
    QVERIFY(!nowhere.ok());
    QVERIFY(!std::filesystem::exists(folder / "missing"));
    std::filesystem::remove_all(folder);
  }

  void missingFileIsRefused() {
    const auto scene = loadSceneFile("/nonexistent/scene.json");
    QVERIFY(!scene.ok());
    QVERIFY2(QString::fromStdString(scene.error()).startsWith("/nonexistent/scene.json: "), scene.error().c_str());
  }
};

QTEST_APPLESS_MAIN(TestSceneJson)
#include "test_scene_json.moc"
