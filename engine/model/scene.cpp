// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/scene.hpp"


namespace posturelab {

double SceneArm::effectiveWidth() const {
  if (width) return *width;
  return definition.links.empty() ? 0.02 : 0.25 * definition.links.front().length;
}

Scene Scene::paperDefaults() {
  Scene scene;
  scene.name = "Paper scenario";
  scene.arm.definition.links.assign(10, LinkDefinition{0.08, 0.3, std::nullopt, std::nullopt, 0.0});
  scene.arm.definition.gravity = 0.0;
  // Lift under the overhead disc, reach over the wall, curl down into the pocket in front of it
  // (min. clearance of the link centre lines 2.6 cm, i.e. 1.6 cm from the 2 cm wide links).
  scene.path.waypoints = {Posture(0.0, 0.0, 0.0), Posture(0.5, 0.0, 0.6), Posture(0.9, -0.4, 0.9),
                          Posture(1.1, -0.9, 0.7)};
  scene.obstacles = {
      Obstacle{CircleObstacle{Eigen::Vector2d(0.3, 0.45), 0.05}, "overhead disc"},
      Obstacle{BoxObstacle{Eigen::Vector2d(0.53, -0.19), Eigen::Vector2d(0.05, 0.28), 0.0}, "wall"},
      Obstacle{PolygonObstacle{{Eigen::Vector2d(0.24, -0.3), Eigen::Vector2d(0.46, -0.3), Eigen::Vector2d(0.36, -0.17)}},
               "pocket floor"},
  };
  // As the reader numbers the obstacles of scenes/paper.json.
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    scene.obstacles[k].id = static_cast<ObstacleId>(k + 1);
  return scene;
}

Eigen::VectorXd Scene::linkLengths() const {
  Eigen::VectorXd lengths(links());
  for (int i = 0; i < links(); ++i) lengths[i] = arm.definition.links[static_cast<std::size_t>(i)].length;
  return lengths;
}

Result<ArmModel> Scene::armModel() const { return ArmModel::create(arm.definition); }

Result<ArmModel> Scene::plantArmModel() const {
  ArmDefinition plant = arm.definition;
  for (auto& link : plant.links) {
    // Scaling the density scales mass and inertia alike: I = s·I_model (s·m·L²/12 by default).
    const double inertia = link.inertia.value_or(link.mass * link.length * link.length / 12.0);
    link.mass *= plantModel.massScale;
    link.inertia = inertia * plantModel.massScale;
  }
  if (plantModel.tipPayload > 0.0 && !plant.links.empty()) {
    // Point mass p at the tip of link n: m' = m + p, c' = (m·c + p·L)/m',
    // I' = I + m·(c − c')² + p·(L − c')² (parallel axis about the new centre of mass).
    LinkDefinition& tip = plant.links.back();
    const double p = plantModel.tipPayload;
    const double m = tip.mass;
    const double c = tip.comOffset.value_or(0.5 * tip.length);
    const double mass = m + p;
    const double com = (m * c + p * tip.length) / mass;
    tip.inertia = *tip.inertia + m * (c - com) * (c - com) + p * (tip.length - com) * (tip.length - com);
    tip.mass = mass;
    tip.comOffset = com;
  }
  return ArmModel::create(plant);
}

Result<Eigen::VectorXd> resolveGain(const GainValue& gain, int n, const std::string& what) {
  if (const auto* number = std::get_if<double>(&gain)) return Eigen::VectorXd::Constant(n, *number).eval();
  const auto& values = std::get<std::vector<double>>(gain);
  if (static_cast<int>(values.size()) != n)
    return fail(what + ": expected " + std::to_string(n) + " numbers (one per link), got " +
                std::to_string(values.size()));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), n).eval();
}

namespace {

Result<std::optional<Eigen::VectorXd>> resolveLimit(const std::optional<GainValue>& limit, int n, const std::string& what) {
  if (!limit) return std::optional<Eigen::VectorXd>{};
  auto values = resolveGain(*limit, n, what);
  if (!values) return values.failure();
  return std::optional<Eigen::VectorXd>(std::move(values).value());
}

}  // namespace

Result<std::optional<Eigen::VectorXd>> Scene::torqueLimits() const {
  return resolveLimit(arm.torqueLimit, links(), "torque_limit");
}

Result<std::optional<Eigen::VectorXd>> Scene::speedLimits() const {
  return resolveLimit(arm.speedLimit, links(), "speed_limit");
}

Result<ControllerSettings> Scene::controllerSettings() const {
  auto kp = resolveGain(controller.kp, links(), "kp");
  if (!kp) return kp.failure();
  auto kv = resolveGain(controller.kv, links(), "kv");
  if (!kv) return kv.failure();
  ControllerSettings settings;
  settings.type = controller.type;
  settings.kp = std::move(*kp);
  settings.kv = std::move(*kv);
  return settings;
}

}  // namespace posturelab
