// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_reader.hpp"

#include <cmath>
#include <cstdint>
#include <exception>
#include <initializer_list>
#include <optional>
#include <utility>
#include <vector>

#include "posturelab/core/message_text.hpp"
#include "posturelab/io/scene_json_pointer.hpp"

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// The one reason a document is refused; thrown inside the reader, caught at its entry.
struct Refusal {
  std::string message;
};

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
  if (!value) refuse(childPointer(pointer, key), "required key is missing" + hint);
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
  for (int j = 0; j < Count; ++j) result[j] = number(value[static_cast<std::size_t>(j)], childPointer(pointer, static_cast<std::size_t>(j)));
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
    for (std::size_t i = 0; i < value.size(); ++i) gains.push_back(number(value[i], childPointer(pointer, i)));
    return gains;
  }
  if (!value.is_number()) refuse(pointer, "expected a number or an array of numbers (one per link), got " + describe(value));
  return number(value, pointer);
}

void readArm(const Json& object, SceneArm& arm, LinksForm& form, SceneExtras& extra) {
  const std::string at = "/arm";
  requireObject(object, at);
  const Json& links = required(object, "links", at, " (a number of links or an array of link objects)");
  if (links.is_array()) {
    form = LinksForm::PerLink;
    array(links, at + "/links", static_cast<std::size_t>(kMaxSceneLinks));
    if (links.empty()) refuse(at + "/links", "needs at least one link");
    for (const char* key : {"link_length", "link_mass", "inertia", "friction"})
      if (member(object, key))
        refuse(childPointer(at, key), "not allowed with a per-link array in /arm/links (give it in each link)");
    arm.definition.links.reserve(links.size());
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string li = childPointer(at + "/links", i);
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
    form = LinksForm::Uniform;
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
  if (const Json* v = member(object, "torque_limit")) arm.torqueLimit = gainOf(*v, at + "/torque_limit");
  if (const Json* v = member(object, "speed_limit")) arm.speedLimit = gainOf(*v, at + "/speed_limit");
  extra.arm = extras(object, {"links", "link_length", "link_mass", "inertia", "friction", "base", "gravity", "width",
                              "torque_limit", "speed_limit"});
}

void readPath(const Json& object, ScenePath& path, ExtraKeys& extra) {
  const std::string at = "/path";
  requireObject(object, at);
  const Json& waypoints = array(required(object, "waypoints", at), at + "/waypoints", static_cast<std::size_t>(kMaxSceneLinks));
  path.waypoints.reserve(waypoints.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) path.waypoints.push_back(numbers<3>(waypoints[k], childPointer(at + "/waypoints", k)));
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
                           {TimingProfile::BangBang, TimingProfile::Trapezoidal, TimingProfile::Quintic,
                            TimingProfile::TimeOptimal});
  if (const Json* v = member(object, "duration")) timing.duration = number(*v, at + "/duration");
  if (const Json* v = member(object, "accel_fraction")) timing.accelFraction = number(*v, at + "/accel_fraction");
  if (const Json* v = member(object, "torque_fraction")) timing.torqueFraction = number(*v, at + "/torque_fraction");
  extra = extras(object, {"profile", "duration", "accel_fraction", "torque_fraction"});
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

void readPlantModel(const Json& object, ScenePlantModel& plant, bool& given, ExtraKeys& extra) {
  const std::string at = "/plant_model";
  requireObject(object, at);
  given = true;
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
    for (std::size_t k = 0; k < points.size(); ++k) polygon.points.push_back(numbers<2>(points[k], childPointer(at + "/points", k)));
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
  readArm(required(document, "arm", ""), scene.arm, file.form.links, extra);
  readPath(required(document, "path", "", " (with \"waypoints\")"), scene.path, extra.path);
  if (const Json* v = member(document, "timing")) readTiming(*v, scene.timing, extra.timing);
  if (const Json* v = member(document, "controller")) readController(*v, scene.controller, extra.controller);
  if (const Json* v = member(document, "simulation")) readSimulation(*v, scene.simulation, extra.simulation);
  if (const Json* v = member(document, "plant_model")) readPlantModel(*v, scene.plantModel, file.form.plantModelGiven, extra.plantModel);
  if (const Json* v = member(document, "obstacles")) {
    const Json& obstacles = array(*v, "/obstacles", static_cast<std::size_t>(kMaxSceneObstacles));
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      // Obstacle k of the file is obstacle id k + 1; its unknown keys are kept under that id.
      ExtraKeys keys;
      Obstacle obstacle = readObstacle(obstacles[k], childPointer("/obstacles", k), keys);
      obstacle.id = static_cast<ObstacleId>(k + 1);
      if (!keys.empty()) extra.obstacles.emplace(obstacle.id, std::move(keys));
      scene.obstacles.push_back(std::move(obstacle));
    }
  }
  extra.document = extras(document, {"format", "version", "name", "arm", "path", "timing", "controller", "simulation",
                                  "plant_model", "obstacles"});
  return file;
}

}  // namespace

Result<SceneFile> readSceneDocument(const nlohmann::ordered_json& document) {
  try {
    return readScene(document);
  } catch (const Refusal& refusal) {
    return fail(refusal.message);
  }
}

}  // namespace posturelab
