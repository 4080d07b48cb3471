// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_writer.hpp"

#include <optional>
#include <utility>
#include <vector>

#include "posturelab/io/scene_json_guard.hpp"

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// The kept members appended to `object` in their order; a known key always wins over a kept one.
void appendExtras(Json& object, const ExtraKeys& extra) {
  for (const auto& [key, text] : extra.members) {
    if (object.contains(key)) continue;
    object[key] = parseKeptJson(text);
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

Json armJson(const SceneArm& arm, LinksForm form, const SceneExtras& extra) {
  Json object = Json::object();
  const auto& links = arm.definition.links;
  if (writesLinksAsCount(arm, form)) {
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
  if (arm.torqueLimit) object["torque_limit"] = gainJson(*arm.torqueLimit);
  if (arm.speedLimit) object["speed_limit"] = gainJson(*arm.speedLimit);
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

}  // namespace

nlohmann::ordered_json sceneDocument(const Scene& scene, const SceneFileForm& form, const SceneExtras& extra) {
  Json document = Json::object();
  document["format"] = kSceneFormat;
  document["version"] = kSceneVersion;
  document["name"] = scene.name;
  document["arm"] = armJson(scene.arm, form.links, extra);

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
  if (scene.timing.profile == TimingProfile::TimeOptimal || scene.timing.torqueFraction != SceneTiming{}.torqueFraction)
    timing["torque_fraction"] = scene.timing.torqueFraction;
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
  if (form.plantModelGiven || plant.massScale != 1.0 || plant.tipPayload != 0.0 || !extra.plantModel.empty()) {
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

}  // namespace posturelab
