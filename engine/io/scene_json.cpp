// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/scene_json.hpp"

#include "engine/core/atomic_file.hpp"
#include "engine/core/message_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// Largest scene file read [bytes]; anything bigger is refused before reading. The largest
/// valid scene (100 000 per-link objects or waypoints) is under 10 MB.
constexpr std::uintmax_t kMaxSceneFileBytes = 64u * 1024u * 1024u;

/// The one reason a document is refused; thrown inside the reader, caught at its entry.
struct Refusal {
  std::string message;
};

/// JSON nesting deeper than this is refused while parsing [levels]. A scene needs 4
/// (document → obstacles → polygon → points → point); unknown keys get room to spare.
/// The limit keeps every later walk over the document (dump, copy) far from the stack's end.
constexpr int kMaxJsonDepth = 256;
/// A document with more JSON values than this is refused while parsing. The largest valid
/// scene (100 000 per-link objects, 100 000 waypoints, obstacles) has about 10⁶; a parsed value
/// costs ≈ 16–64 bytes, so this bounds the parse at a few hundred MB.
constexpr std::size_t kMaxJsonValues = 8'000'000;

[[noreturn]] void refuse(const std::string& pointer, const std::string& reason) {
  throw Refusal{pointer + ": " + reason};
}

/// A short preview of a value for messages, built without recursion: a scalar as written
/// (strings cut to kPreviewCharacters at a UTF-8 character boundary), a container by its size.
/// (dump() of a whole value recurses once per nesting level and can be megabytes long.)
std::string describe(const Json& value) {
  constexpr std::size_t kPreviewCharacters = 37;
  if (value.is_array()) return "array of " + std::to_string(value.size()) + (value.size() == 1 ? " entry" : " entries");
  if (value.is_object()) return "object of " + std::to_string(value.size()) + (value.size() == 1 ? " key" : " keys");
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    if (text.size() <= kPreviewCharacters) return "string " + Json(text).dump();
    std::size_t cut = kPreviewCharacters;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u) --cut;
    return "string " + Json(text.substr(0, cut)).dump() + "...";
  }
  return std::string(value.type_name()) + " " + value.dump();
}

/// The JSON pointer of member `key` of the value at `pointer`, for a one-line message:
/// RFC 6901 ('~' → "~0", '/' → "~1"), then control characters escaped and a long key cut
/// (printableText), so that a key such as "a\nb" cannot break the message into two lines.
std::string child(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer + "/" + printableText(escaped);
}

std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

const Json& requireObject(const Json& value, const std::string& pointer) {
  if (!value.is_object()) refuse(pointer.empty() ? "(document)" : pointer, "expected an object, got " + describe(value));
  return value;
}

const Json* member(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const Json& required(const Json& object, const char* key, const std::string& pointer, const std::string& hint = "") {
  const Json* value = member(object, key);
  if (!value) refuse(child(pointer, key), "required key is missing" + hint);
  return *value;
}

double number(const Json& value, const std::string& pointer) {
  if (!value.is_number()) refuse(pointer, "expected a number, got " + describe(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) refuse(pointer, "must be finite");
  return x;
}

long long integer(const Json& value, const std::string& pointer) {
  if (value.is_number_unsigned()) {
    const auto x = value.get<std::uint64_t>();
    if (x > static_cast<std::uint64_t>(1) << 62) refuse(pointer, "integer out of range (" + describe(value) + ")");
    return static_cast<long long>(x);
  }
  if (!value.is_number_integer()) refuse(pointer, "expected an integer, got " + describe(value));
  return value.get<long long>();
}

const std::string& string(const Json& value, const std::string& pointer) {
  if (!value.is_string()) refuse(pointer, "expected a string, got " + describe(value));
  return value.get_ref<const std::string&>();
}

/// A JSON array of exactly `count` numbers.
template <int Count>
Eigen::Matrix<double, Count, 1> numbers(const Json& value, const std::string& pointer) {
  if (!value.is_array() || value.size() != Count) {
    const std::string got = value.is_array() ? std::to_string(value.size()) : describe(value);
    refuse(pointer, "expected " + std::to_string(Count) + " numbers, got " + got);
  }
  Eigen::Matrix<double, Count, 1> result;
  for (int j = 0; j < Count; ++j) result[j] = number(value[static_cast<std::size_t>(j)], child(pointer, static_cast<std::size_t>(j)));
  return result;
}

const Json& array(const Json& value, const std::string& pointer, std::size_t maxSize) {
  if (!value.is_array()) refuse(pointer, "expected an array, got " + describe(value));
  if (value.size() > maxSize)
    refuse(pointer, "at most " + std::to_string(maxSize) + " entries (got " + std::to_string(value.size()) + ")");
  return value;
}

/// Looks a name up with one of simulation_settings' tables; refuses listing the accepted names.
template <class Enum, class Lookup>
Enum named(const Json& value, const std::string& pointer, const char* what, Lookup lookup,
           std::initializer_list<Enum> all) {
  const std::string& name = string(value, pointer);
  if (const auto found = lookup(name)) return *found;
  std::string accepted;
  for (Enum e : all) accepted += (accepted.empty() ? "" : ", ") + std::string(toString(e));
  refuse(pointer, "unknown " + std::string(what) + " '" + printableText(name) + "' (accepted: " + accepted + ")");
}

/// Every member of `object` not in `known`, as (key, JSON text).
ExtraKeys extras(const Json& object, std::initializer_list<const char*> known) {
  ExtraKeys result;
  for (const auto& [key, value] : object.items()) {
    bool isKnown = false;
    for (const char* k : known) isKnown = isKnown || key == k;
    if (!isKnown) result.members.emplace_back(key, value.dump());
  }
  return result;
}

std::optional<double> inertiaOf(const Json& value, const std::string& pointer) {
  if (value.is_string()) {
    if (value.get_ref<const std::string&>() == "uniform-beam") return std::nullopt;
    refuse(pointer, "unknown inertia '" + printableText(value.get_ref<const std::string&>()) +
                        "' (accepted: \"uniform-beam\" or a number [kg*m^2] about the centre of mass)");
  }
  if (!value.is_number()) refuse(pointer, "expected \"uniform-beam\" or a number, got " + describe(value));
  return number(value, pointer);
}

GainValue gainOf(const Json& value, const std::string& pointer) {
  if (value.is_array()) {
    array(value, pointer, static_cast<std::size_t>(kMaxSceneLinks));
    std::vector<double> gains;
    gains.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) gains.push_back(number(value[i], child(pointer, i)));
    return gains;
  }
  if (!value.is_number()) refuse(pointer, "expected a number or an array of numbers (one per link), got " + describe(value));
  return number(value, pointer);
}

void readArm(const Json& object, SceneArm& arm, SceneExtras& extra) {
  const std::string at = "/arm";
  requireObject(object, at);
  const Json& links = required(object, "links", at, " (a number of links or an array of link objects)");
  if (links.is_array()) {
    arm.linksForm = LinksForm::PerLink;
    array(links, at + "/links", static_cast<std::size_t>(kMaxSceneLinks));
    if (links.empty()) refuse(at + "/links", "needs at least one link");
    for (const char* key : {"link_length", "link_mass", "inertia", "friction"})
      if (member(object, key))
        refuse(child(at, key), "not allowed with a per-link array in /arm/links (give it in each link)");
    arm.definition.links.reserve(links.size());
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string li = child(at + "/links", i);
      const Json& link = requireObject(links[i], li);
      LinkDefinition definition;
      definition.length = number(required(link, "length", li), li + "/length");
      definition.mass = number(required(link, "mass", li), li + "/mass");
      if (const Json* v = member(link, "inertia")) definition.inertia = inertiaOf(*v, li + "/inertia");
      if (const Json* v = member(link, "com_offset")) definition.comOffset = number(*v, li + "/com_offset");
      if (const Json* v = member(link, "friction")) definition.friction = number(*v, li + "/friction");
      arm.definition.links.push_back(definition);
      extra.links.push_back(extras(link, {"length", "mass", "inertia", "com_offset", "friction"}));
    }
    while (!extra.links.empty() && extra.links.back().empty()) extra.links.pop_back();
  } else {
    arm.linksForm = LinksForm::Uniform;
    if (!links.is_number_integer() && !links.is_number_unsigned())
      refuse(at + "/links", "expected a whole number of links or an array of link objects, got " + describe(links));
    const long long n = integer(links, at + "/links");
    // Checked before anything of size n is allocated.
    if (n < 1 || n > kMaxSceneLinks)
      refuse(at + "/links", "the number of links must be between 1 and " + std::to_string(kMaxSceneLinks) +
                                " (got " + std::to_string(n) + ")");
    LinkDefinition definition;
    definition.length = number(required(object, "link_length", at, " (length of every link [m])"), at + "/link_length");
    definition.mass = number(required(object, "link_mass", at, " (mass of every link [kg])"), at + "/link_mass");
    if (const Json* v = member(object, "inertia")) definition.inertia = inertiaOf(*v, at + "/inertia");
    if (const Json* v = member(object, "friction")) definition.friction = number(*v, at + "/friction");
    arm.definition.links.assign(static_cast<std::size_t>(n), definition);
  }
  if (const Json* v = member(object, "base")) arm.base = numbers<2>(*v, at + "/base");
  if (const Json* v = member(object, "gravity")) arm.definition.gravity = number(*v, at + "/gravity");
  if (const Json* v = member(object, "width")) arm.width = number(*v, at + "/width");
  extra.arm = extras(object, {"links", "link_length", "link_mass", "inertia", "friction", "base", "gravity", "width"});
}

void readPath(const Json& object, ScenePath& path, ExtraKeys& extra) {
  const std::string at = "/path";
  requireObject(object, at);
  const Json& waypoints = array(required(object, "waypoints", at), at + "/waypoints", static_cast<std::size_t>(kMaxSceneLinks));
  path.waypoints.reserve(waypoints.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) path.waypoints.push_back(numbers<3>(waypoints[k], child(at + "/waypoints", k)));
  if (const Json* v = member(object, "interpolation"))
    path.interpolation = named(*v, at + "/interpolation", "interpolation", pathInterpolationFromString,
                               {PathInterpolation::CubicSpline, PathInterpolation::Linear});
  extra = extras(object, {"waypoints", "interpolation"});
}

void readTiming(const Json& object, SceneTiming& timing, ExtraKeys& extra) {
  const std::string at = "/timing";
  requireObject(object, at);
  if (const Json* v = member(object, "profile"))
    timing.profile = named(*v, at + "/profile", "profile", timingProfileFromString,
                           {TimingProfile::BangBang, TimingProfile::Trapezoidal, TimingProfile::Quintic});
  if (const Json* v = member(object, "duration")) timing.duration = number(*v, at + "/duration");
  if (const Json* v = member(object, "accel_fraction")) timing.accelFraction = number(*v, at + "/accel_fraction");
  extra = extras(object, {"profile", "duration", "accel_fraction"});
}

void readController(const Json& object, SceneController& controller, ExtraKeys& extra) {
  const std::string at = "/controller";
  requireObject(object, at);
  if (const Json* v = member(object, "type"))
    controller.type = named(*v, at + "/type", "controller", controllerTypeFromString,
                            {ControllerType::Feedforward, ControllerType::Pd, ControllerType::OpenLoop,
                             ControllerType::ComputedTorque});
  if (const Json* v = member(object, "kp")) controller.kp = gainOf(*v, at + "/kp");
  if (const Json* v = member(object, "kv")) controller.kv = gainOf(*v, at + "/kv");
  extra = extras(object, {"type", "kp", "kv"});
}

void readSimulation(const Json& object, SceneSimulation& simulation, ExtraKeys& extra) {
  const std::string at = "/simulation";
  requireObject(object, at);
  if (const Json* v = member(object, "dt")) simulation.dt = number(*v, at + "/dt");
  if (const Json* v = member(object, "integrator"))
    simulation.integrator = named(*v, at + "/integrator", "integrator", integratorTypeFromString,
                                  {IntegratorType::Euler, IntegratorType::SemiImplicitEuler, IntegratorType::Rk4});
  if (const Json* v = member(object, "plant"))
    simulation.plant = named(*v, at + "/plant", "plant", plantTypeFromString, {PlantType::Rigid, PlantType::Box2d});
  if (const Json* v = member(object, "substeps")) {
    const long long substeps = integer(*v, at + "/substeps");
    if (substeps < 1 || substeps > kMaxSubsteps)
      refuse(at + "/substeps", "must be between 1 and " + std::to_string(kMaxSubsteps) + " (got " +
                                   std::to_string(substeps) + ")");
    simulation.substeps = static_cast<int>(substeps);
  }
  extra = extras(object, {"dt", "integrator", "plant", "substeps"});
}

void readPlantModel(const Json& object, ScenePlantModel& plant, ExtraKeys& extra) {
  const std::string at = "/plant_model";
  requireObject(object, at);
  plant.present = true;
  if (const Json* v = member(object, "mass_scale")) plant.massScale = number(*v, at + "/mass_scale");
  if (const Json* v = member(object, "tip_payload")) plant.tipPayload = number(*v, at + "/tip_payload");
  extra = extras(object, {"mass_scale", "tip_payload"});
}

Obstacle readObstacle(const Json& object, const std::string& at, ExtraKeys& extra) {
  requireObject(object, at);
  const std::string& type = string(required(object, "type", at, " (circle, box or polygon)"), at + "/type");
  Obstacle obstacle;
  if (const Json* v = member(object, "name")) obstacle.name = string(*v, at + "/name");
  if (type == "circle") {
    CircleObstacle circle;
    circle.center = numbers<2>(required(object, "center", at), at + "/center");
    circle.radius = number(required(object, "radius", at), at + "/radius");
    obstacle.shape = circle;
    extra = extras(object, {"type", "name", "center", "radius"});
  } else if (type == "box") {
    BoxObstacle box;
    box.center = numbers<2>(required(object, "center", at), at + "/center");
    box.size = numbers<2>(required(object, "size", at), at + "/size");
    box.angle = 0.0;
    if (const Json* v = member(object, "angle")) box.angle = number(*v, at + "/angle");
    obstacle.shape = box;
    extra = extras(object, {"type", "name", "center", "size", "angle"});
  } else if (type == "polygon") {
    PolygonObstacle polygon;
    const Json& points = array(required(object, "points", at), at + "/points", static_cast<std::size_t>(kMaxPolygonPoints));
    for (std::size_t k = 0; k < points.size(); ++k) polygon.points.push_back(numbers<2>(points[k], child(at + "/points", k)));
    obstacle.shape = std::move(polygon);
    extra = extras(object, {"type", "name", "points"});
  } else {
    refuse(at + "/type", "unknown obstacle type '" + type + "' (accepted: circle, box, polygon)");
  }
  return obstacle;
}

SceneFile readScene(const Json& document) {
  requireObject(document, "");
  const Json& format = required(document, "format", "", " (expected \"posturelab-scene\")");
  if (string(format, "/format") != kSceneFormat)
    refuse("/format", "unsupported format '" + printableText(format.get_ref<const std::string&>()) + "' (expected \"posturelab-scene\")");
  const Json& version = required(document, "version", "", " (expected 1)");
  if (!version.is_number_integer() || integer(version, "/version") != kSceneVersion)
    refuse("/version", "unsupported version " + (version.is_number() ? version.dump() : describe(version)) +
                           " (this build reads version " +
                           std::to_string(kSceneVersion) + ")");
  SceneFile file;
  Scene& scene = file.scene;
  SceneExtras& extra = file.extras;
  if (const Json* v = member(document, "name")) scene.name = string(*v, "/name");
  readArm(required(document, "arm", ""), scene.arm, extra);
  readPath(required(document, "path", "", " (with \"waypoints\")"), scene.path, extra.path);
  if (const Json* v = member(document, "timing")) readTiming(*v, scene.timing, extra.timing);
  if (const Json* v = member(document, "controller")) readController(*v, scene.controller, extra.controller);
  if (const Json* v = member(document, "simulation")) readSimulation(*v, scene.simulation, extra.simulation);
  if (const Json* v = member(document, "plant_model")) readPlantModel(*v, scene.plantModel, extra.plantModel);
  if (const Json* v = member(document, "obstacles")) {
    const Json& obstacles = array(*v, "/obstacles", static_cast<std::size_t>(kMaxSceneObstacles));
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      // Obstacle k of the file is obstacle id k + 1; its unknown keys are kept under that id.
      ExtraKeys keys;
      Obstacle obstacle = readObstacle(obstacles[k], child("/obstacles", k), keys);
      obstacle.id = static_cast<ObstacleId>(k + 1);
      if (!keys.empty()) extra.obstacles.emplace(obstacle.id, std::move(keys));
      scene.obstacles.push_back(std::move(obstacle));
    }
  }
  extra.document = extras(document, {"format", "version", "name", "arm", "path", "timing", "controller", "simulation",
                                  "plant_model", "obstacles"});
  return file;
}

// ----- writing -----

Json parseKept(const std::string& text);

void appendExtras(Json& object, const ExtraKeys& extra) {
  for (const auto& [key, text] : extra.members) {
    if (object.contains(key)) continue;  // a known key always wins over a kept one
    object[key] = parseKept(text);
  }
}

Json vector2(const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); }

Json gainJson(const GainValue& gain) {
  if (const auto* number = std::get_if<double>(&gain)) return *number;
  return Json(std::get<std::vector<double>>(gain));
}

Json inertiaJson(const std::optional<double>& inertia) {
  if (inertia) return *inertia;
  return "uniform-beam";
}

bool allLinksEqual(const SceneArm& arm) {
  const auto& links = arm.definition.links;
  if (links.empty() || links.front().comOffset) return false;
  for (const auto& link : links) {
    if (link.length != links.front().length || link.mass != links.front().mass ||
        link.inertia != links.front().inertia || link.friction != links.front().friction || link.comOffset)
      return false;
  }
  return true;
}

Json armJson(const SceneArm& arm, const SceneExtras& extra) {
  Json object = Json::object();
  const auto& links = arm.definition.links;
  if (arm.linksForm == LinksForm::Uniform && allLinksEqual(arm)) {
    const LinkDefinition& link = links.front();
    object["links"] = links.size();
    object["link_length"] = link.length;
    object["link_mass"] = link.mass;
    object["inertia"] = inertiaJson(link.inertia);
    if (link.friction != 0.0) object["friction"] = link.friction;
  } else {
    Json array = Json::array();
    for (std::size_t i = 0; i < links.size(); ++i) {
      const LinkDefinition& link = links[i];
      Json entry = Json::object();
      entry["length"] = link.length;
      entry["mass"] = link.mass;
      entry["inertia"] = inertiaJson(link.inertia);
      if (link.comOffset) entry["com_offset"] = *link.comOffset;
      if (link.friction != 0.0) entry["friction"] = link.friction;
      if (const ExtraKeys* keys = extra.link(i)) appendExtras(entry, *keys);
      array.push_back(std::move(entry));
    }
    object["links"] = std::move(array);
  }
  object["base"] = vector2(arm.base);
  object["gravity"] = arm.definition.gravity;
  if (arm.width) object["width"] = *arm.width;
  appendExtras(object, extra.arm);
  return object;
}

Json obstacleJson(const Obstacle& obstacle, const ExtraKeys* extra) {
  Json object = Json::object();
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) {
    object["type"] = "circle";
    if (!obstacle.name.empty()) object["name"] = obstacle.name;
    object["center"] = vector2(circle->center);
    object["radius"] = circle->radius;
  } else if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
    object["type"] = "box";
    if (!obstacle.name.empty()) object["name"] = obstacle.name;
    object["center"] = vector2(box->center);
    object["size"] = vector2(box->size);
    object["angle"] = box->angle;
  } else {
    object["type"] = "polygon";
    if (!obstacle.name.empty()) object["name"] = obstacle.name;
    Json points = Json::array();
    for (const auto& p : std::get<PolygonObstacle>(obstacle.shape).points) points.push_back(vector2(p));
    object["points"] = std::move(points);
  }
  if (extra) appendExtras(object, *extra);
  return object;
}

Json sceneDocument(const Scene& scene, const SceneExtras& extra) {
  Json document = Json::object();
  document["format"] = kSceneFormat;
  document["version"] = kSceneVersion;
  document["name"] = scene.name;
  document["arm"] = armJson(scene.arm, extra);

  Json path = Json::object();
  Json waypoints = Json::array();
  for (const auto& w : scene.path.waypoints) waypoints.push_back(Json::array({w[0], w[1], w[2]}));
  path["waypoints"] = std::move(waypoints);
  path["interpolation"] = toString(scene.path.interpolation);
  appendExtras(path, extra.path);
  document["path"] = std::move(path);

  Json timing = Json::object();
  timing["profile"] = toString(scene.timing.profile);
  timing["duration"] = scene.timing.duration;
  if (scene.timing.profile == TimingProfile::Trapezoidal || scene.timing.accelFraction != SceneTiming{}.accelFraction)
    timing["accel_fraction"] = scene.timing.accelFraction;
  appendExtras(timing, extra.timing);
  document["timing"] = std::move(timing);

  Json controller = Json::object();
  controller["type"] = toString(scene.controller.type);
  controller["kp"] = gainJson(scene.controller.kp);
  controller["kv"] = gainJson(scene.controller.kv);
  appendExtras(controller, extra.controller);
  document["controller"] = std::move(controller);

  Json simulation = Json::object();
  simulation["dt"] = scene.simulation.dt;
  simulation["integrator"] = toString(scene.simulation.integrator);
  simulation["plant"] = toString(scene.simulation.plant);
  simulation["substeps"] = scene.simulation.substeps;
  appendExtras(simulation, extra.simulation);
  document["simulation"] = std::move(simulation);

  const ScenePlantModel& plant = scene.plantModel;
  if (plant.present || plant.massScale != 1.0 || plant.tipPayload != 0.0 || !extra.plantModel.empty()) {
    Json object = Json::object();
    object["mass_scale"] = plant.massScale;
    object["tip_payload"] = plant.tipPayload;
    appendExtras(object, extra.plantModel);
    document["plant_model"] = std::move(object);
  }

  Json obstacles = Json::array();
  for (const Obstacle& obstacle : scene.obstacles) obstacles.push_back(obstacleJson(obstacle, extra.obstacle(obstacle.id)));
  document["obstacles"] = std::move(obstacles);
  appendExtras(document, extra.document);
  return document;
}

/// Pretty printing with 2-space indents, but arrays of plain values on one line
/// ([0.6, -0.3, 0.5]), so waypoints and points read as rows. Numbers via dump(): shortest
/// text that reads back to the same double.
void print(const Json& value, std::string& out, int indent) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string close(static_cast<std::size_t>(indent), ' ');
  if (value.is_object()) {
    if (value.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      if (!first) out += ",\n";
      first = false;
      out += pad + Json(key).dump() + ": ";
      print(item, out, indent + 2);
    }
    out += "\n" + close + "}";
    return;
  }
  if (value.is_array()) {
    bool flat = true;
    for (const auto& item : value) flat = flat && !item.is_structured();
    if (flat) {
      out += "[";
      for (std::size_t k = 0; k < value.size(); ++k) out += (k ? ", " : "") + value[k].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < value.size(); ++k) {
      out += pad;
      print(value[k], out, indent + 2);
      out += k + 1 < value.size() ? ",\n" : "\n";
    }
    out += close + "]";
    return;
  }
  out += value.dump();
}

std::string errnoText() { return std::strerror(errno); }

/// Builds the document from nlohmann's SAX events (Json::sax_parse) and watches them on the way:
/// refuses nesting deeper than kMaxJsonDepth, more than kMaxJsonValues values and a key given
/// twice in one object, each with the JSON pointer of where it happened. Every event costs
/// O(1) (a key O(its length)), so the parse is linear in the file. Two quadratic costs of
/// nlohmann's own builders are avoided: the parser-callback builder (used before) rescans the
/// enclosing array at the end of every object in it, and both builders insert a member into an
/// ordered_json object by searching its keys (ordered_map is a vector); here a member is
/// appended, the duplicate check being this class's own hash set. No recursion.
class ParseGuard {
 public:
  explicit ParseGuard(Json& document) : document_(document) {}

  bool null() { return place(nullptr); }
  bool boolean(bool value) { return place(value); }
  bool number_integer(Json::number_integer_t value) { return place(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return place(value); }
  bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) { return place(value); }
  bool string(Json::string_t& value) { return place(std::move(value)); }
  bool binary(Json::binary_t& value) { return place(Json::binary(std::vector<std::uint8_t>(value.begin(), value.end()))); }
  bool start_object(std::size_t /*size*/) { return open(Json::object()); }
  bool start_array(std::size_t /*size*/) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(Json::string_t& key) {
    Frame& object = frames_.back();
    if (!object.keys.insert(key).second)
      throw Refusal{child(path(frames_.size() - 1), key) + ": duplicate key (given twice in one object)"};
    object.key = key;
    // Appended, not searched for: the key is new (checked above).
    auto& members = object.value->get_ref<Json::object_t&>();
    members.emplace_back(std::move(key), nullptr);
    member_ = &members.back().second;
    return true;
  }
  /// Throws `error` as its own type (nlohmann's parse_error, out_of_range …), as Json::parse does.
  template <class Exception>
  bool parse_error(std::size_t /*position*/, const std::string& /*token*/, const Exception& error) {
    throw error;
  }

 private:
  struct Frame {
    bool isObject = false;
    std::size_t entries = 0;  ///< array: entries opened so far (the current one is entries − 1)
    std::string key;          ///< object: the current member's key
    std::unordered_set<std::string> keys;
    Json* value = nullptr;    ///< the container being filled (its parent does not grow meanwhile)
  };

  /// A value starts: it is counted and stored where it belongs (the document, the end of the
  /// enclosing array, or the member the last key opened). Returns where it is.
  template <class Value>
  Json* store(Value&& value) {
    countValue();
    if (frames_.empty()) {
      document_ = Json(std::forward<Value>(value));
      return &document_;
    }
    Frame& parent = frames_.back();
    if (!parent.isObject) {
      auto& entries = parent.value->get_ref<Json::array_t&>();
      entries.emplace_back(std::forward<Value>(value));
      return &entries.back();
    }
    *member_ = Json(std::forward<Value>(value));
    return member_;
  }
  template <class Value>
  bool place(Value&& value) {
    store(std::forward<Value>(value));
    return true;
  }

  /// A container starts: one more value, one level deeper.
  bool open(Json container) {
    if (frames_.size() + 1 > static_cast<std::size_t>(kMaxJsonDepth)) {
      countValue();
      throw Refusal{pointer(frames_.size()) + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                    " levels (a scene needs 4)"};
    }
    const bool isObject = container.is_object();
    Json* stored = store(std::move(container));
    frames_.push_back(Frame{isObject, 0, {}, {}, stored});
    return true;
  }
  bool close() {
    if (!frames_.empty()) frames_.pop_back();
    return true;
  }

  /// A value starts: the enclosing array has one more entry.
  void countValue() {
    if (++values_ > kMaxJsonValues)
      throw Refusal{pointer(frames_.size()) + ": more than " + std::to_string(kMaxJsonValues) +
                    " JSON values, far more than any scene has"};
    if (!frames_.empty() && !frames_.back().isObject) ++frames_.back().entries;
  }

  /// JSON pointer of the value the first `levels` open containers lead to ("" for the document).
  std::string path(std::size_t levels) const {
    std::string result;
    for (std::size_t k = 0; k < levels && k < frames_.size(); ++k) {
      const Frame& frame = frames_[k];
      result = frame.isObject ? child(result, frame.key) : child(result, frame.entries == 0 ? 0 : frame.entries - 1);
    }
    return result;
  }
  /// The same for messages: "(document)" for the document itself.
  std::string pointer(std::size_t levels) const {
    std::string result = path(levels);
    return result.empty() ? "(document)" : result;
  }

  Json& document_;
  Json* member_ = nullptr;  ///< object: the value of the member the last key opened
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

/// A kept unknown value (its text, as read and checked by ParseGuard) back as a value, in
/// linear time (Json::parse inserts an object's members by searching its keys). Text that is
/// not JSON gives a discarded value, as Json::parse(text, nullptr, false) does.
Json parseKept(const std::string& text) {
  Json value;
  try {
    ParseGuard guard(value);
    Json::sax_parse(text.begin(), text.end(), &guard);
  } catch (const Refusal&) {
    return Json(Json::value_t::discarded);
  } catch (const nlohmann::json::exception&) {
    return Json(Json::value_t::discarded);
  }
  return value;
}

/// The encoding of text that is not UTF-8 JSON, recognised by its byte-order mark or by the
/// zero bytes of UTF-16/32 around ASCII; nullptr when it may be UTF-8.
const char* foreignEncoding(std::string_view text) {
  auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0x100u; };
  if (byte(0) == 0x00 && byte(1) == 0x00 && byte(2) == 0xFE && byte(3) == 0xFF) return "UTF-32";
  if (byte(0) == 0xFF && byte(1) == 0xFE && byte(2) == 0x00 && byte(3) == 0x00) return "UTF-32";
  if ((byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0xFF && byte(1) == 0xFE)) return "UTF-16";
  if (text.size() >= 4 && byte(0) != 0 && byte(1) == 0 && byte(2) == 0 && byte(3) == 0) return "UTF-32";
  if (text.size() >= 4 && byte(0) == 0 && byte(1) == 0 && byte(2) == 0 && byte(3) != 0) return "UTF-32";
  if (text.size() >= 2 && ((byte(0) == 0) != (byte(1) == 0))) return "UTF-16";
  return nullptr;
}

/// The scene of a read file, its unknown keys dropped.
Result<Scene> sceneOf(Result<SceneFile> file) {
  if (!file) return file.failure();
  return std::move(file->scene);
}

}  // namespace

Result<SceneFile> parseSceneFileDocument(const nlohmann::ordered_json& document) {
  try {
    SceneFile file = readScene(document);
    if (auto valid = validateScene(file.scene); !valid) return valid.failure();
    return file;
  } catch (const Refusal& refusal) {
    return fail(refusal.message);
  } catch (const std::exception& error) {
    return fail(std::string("scene: ") + error.what());
  }
}

Result<SceneFile> parseSceneFile(std::string_view text) {
  if (const char* encoding = foreignEncoding(text))
    return fail(std::string("the file is ") + encoding + "; save it as UTF-8");
  Json document;
  try {
    ParseGuard guard(document);
    Json::sax_parse(text.begin(), text.end(), &guard);
  } catch (const Refusal& refusal) {
    return fail(refusal.message);
  } catch (const nlohmann::json::parse_error& error) {
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error …"
    std::string message = error.what();
    const auto at = message.find("at line ");
    if (at != std::string::npos) return fail("malformed JSON " + message.substr(at));
    return fail("malformed JSON at byte " + std::to_string(error.byte) + ": " + message);
  } catch (const nlohmann::json::exception& error) {
    // e.g. "[json.exception.out_of_range.406] number overflow parsing '1e400'": no position is
    // reported, so locate the quoted literal in the text.
    std::string message = error.what();
    const auto bracket = message.find("] ");
    if (bracket != std::string::npos) message = message.substr(bracket + 2);
    const auto open = message.find('\'');
    const auto close = message.rfind('\'');
    if (open != std::string::npos && close > open) {
      const auto at = text.find(message.substr(open + 1, close - open - 1));
      if (at != std::string_view::npos) {
        const auto before = text.substr(0, at);
        const auto line = 1 + std::count(before.begin(), before.end(), '\n');
        const auto lineStart = before.rfind('\n');
        const auto column = at - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
        return fail("malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                    message);
      }
    }
    return fail("malformed JSON: " + message);
  }
  return parseSceneFileDocument(document);
}

Result<SceneFile> readSceneFile(const std::string& path) {
  std::error_code code;
  if (std::filesystem::is_directory(path, code)) return fail(path + ": is a directory, not a scene file");
  const auto size = std::filesystem::file_size(path, code);
  if (code) return fail(path + ": cannot read (" + code.message() + ")");
  if (size > kMaxSceneFileBytes)
    return fail(path + ": " + std::to_string(size) + " bytes, larger than any scene file (limit " +
                std::to_string(kMaxSceneFileBytes) + ")");
  std::ifstream file(path, std::ios::binary);
  if (!file) return fail(path + ": cannot open (" + errnoText() + ")");
  // Read straight into one buffer of the file's size (no stream copies); a file that grows
  // while it is read is cut at the limit and then refused as malformed.
  std::string text(static_cast<std::size_t>(size), '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (file.bad()) return fail(path + ": read error (" + errnoText() + ")");
  text.resize(static_cast<std::size_t>(file.gcount()));
  auto scene = parseSceneFile(text);
  if (!scene) return fail(path + ": " + scene.error());
  return scene;
}

Result<Scene> parseSceneDocument(const nlohmann::ordered_json& document) { return sceneOf(parseSceneFileDocument(document)); }
Result<Scene> parseScene(std::string_view text) { return sceneOf(parseSceneFile(text)); }
Result<Scene> loadSceneFile(const std::string& path) { return sceneOf(readSceneFile(path)); }

std::string sceneToJson(const Scene& scene, const SceneExtras& extras) {
  std::string out;
  print(sceneDocument(scene, extras), out, 0);
  out += "\n";
  return out;
}

std::string sceneToJson(const SceneFile& file) { return sceneToJson(file.scene, file.extras); }

Result<std::monostate> saveSceneFile(const Scene& scene, const std::string& path) {
  return saveSceneFile(SceneFile(scene), path);
}

Result<std::monostate> saveSceneFile(const SceneFile& file, const std::string& path) {
  return writeFileAtomically(path, sceneToJson(file));
}

}  // namespace posturelab
