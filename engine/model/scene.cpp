// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/scene.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace posturelab {
namespace {

/// The shortest text that reads back as `value` ("0.1", "1e-06", "1e+300").
std::string describe(double value) {
  char text[64];
  const auto written = std::to_chars(text, text + sizeof text, value);
  return std::string(text, written.ptr);
}

bool finite(double value) { return std::isfinite(value); }

/// Twice the signed area of a polygon (shoelace) [m²].
double twiceSignedArea(const std::vector<Eigen::Vector2d>& p) {
  double sum = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % p.size()];
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool onSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

/// Closed segments [a, b] and [c, d] share a point.
bool segmentsTouch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && onSegment(a, c, d)) || (d2 == 0 && onSegment(b, c, d)) ||
         (d3 == 0 && onSegment(c, a, b)) || (d4 == 0 && onSegment(d, a, b));
}

/// Links are written as a count when they were given so and are still all equal.
bool writtenUniform(const SceneArm& arm) {
  const auto& links = arm.definition.links;
  if (arm.linksForm != LinksForm::Uniform || links.empty()) return false;
  if (links.front().comOffset) return false;
  for (const auto& link : links)
    if (link != links.front()) return false;
  return true;
}

Result<std::monostate> checkPositive(double value, const std::string& pointer) {
  if (!finite(value) || value <= 0.0) return fail(pointer + ": must be a finite number > 0 (got " + describe(value) + ")");
  return std::monostate{};
}

Result<std::monostate> checkNonNegative(double value, const std::string& pointer) {
  if (!finite(value) || value < 0.0) return fail(pointer + ": must be a finite number >= 0 (got " + describe(value) + ")");
  return std::monostate{};
}

Result<std::monostate> checkFinite(const Eigen::Vector2d& value, const std::string& pointer) {
  for (int j = 0; j < 2; ++j)
    if (!finite(value[j])) return fail(pointer + "/" + std::to_string(j) + ": must be finite (got " + describe(value[j]) + ")");
  return std::monostate{};
}

/// value in [lo, hi] (finite); the message gives the range and the unit.
Result<std::monostate> checkRange(double value, double lo, double hi, const std::string& pointer, const char* unit) {
  if (!finite(value) || value < lo || value > hi)
    return fail(pointer + ": must be between " + describe(lo) + " and " + describe(hi) +
                (*unit ? std::string(" ") + unit : std::string()) + " (got " + describe(value) + ")");
  return std::monostate{};
}

Result<std::monostate> checkLength(double value, const std::string& pointer) {
  if (auto positive = checkPositive(value, pointer); !positive) return positive;
  return checkRange(value, kMinSceneLength, kMaxSceneExtent, pointer, "m");
}

Result<std::monostate> checkPoint(const Eigen::Vector2d& value, const std::string& pointer) {
  if (auto ok = checkFinite(value, pointer); !ok) return ok;
  for (int j = 0; j < 2; ++j)
    if (auto ok = checkRange(value[j], -kMaxSceneExtent, kMaxSceneExtent, pointer + "/" + std::to_string(j), "m"); !ok)
      return ok;
  return std::monostate{};
}

#define POSTURELAB_CHECK(expression)             \
  do {                                           \
    if (auto checked = (expression); !checked)   \
      return checked.failure();              \
  } while (false)

Result<std::monostate> validateArm(const SceneArm& arm) {
  const auto& links = arm.definition.links;
  const auto n = links.size();
  if (n < 1 || n > static_cast<std::size_t>(kMaxSceneLinks))
    return fail("/arm/links: the number of links must be between 1 and " + std::to_string(kMaxSceneLinks) +
                " (got " + std::to_string(n) + ")");
  const bool uniform = writtenUniform(arm);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const LinkDefinition& link = links[i];
    total += link.length;
    if (uniform && i > 0) continue;
    const std::string at = "/arm/links/" + std::to_string(i) + "/";
    POSTURELAB_CHECK(checkLength(link.length, uniform ? "/arm/link_length" : at + "length"));
    const std::string massAt = uniform ? "/arm/link_mass" : at + "mass";
    POSTURELAB_CHECK(checkPositive(link.mass, massAt));
    POSTURELAB_CHECK(checkRange(link.mass, kMinLinkMass, kMaxSceneMass, massAt, "kg"));
    if (link.inertia) {
      const std::string inertiaAt = uniform ? "/arm/inertia" : at + "inertia";
      POSTURELAB_CHECK(checkPositive(*link.inertia, inertiaAt));
      POSTURELAB_CHECK(checkRange(*link.inertia, kMinLinkInertia, kMaxLinkInertia, inertiaAt, "kg*m^2"));
    }
    const std::string frictionAt = uniform ? "/arm/friction" : at + "friction";
    POSTURELAB_CHECK(checkNonNegative(link.friction, frictionAt));
    POSTURELAB_CHECK(checkRange(link.friction, 0.0, kMaxFriction, frictionAt, "N*m*s/rad"));
    if (link.comOffset && (!finite(*link.comOffset) || *link.comOffset < 0.0 || *link.comOffset > link.length))
      return fail(at + "com_offset: must lie on the link, in [0, length " + describe(link.length) + "] (got " +
                  describe(*link.comOffset) + ")");
  }
  if (total > kMaxSceneExtent)
    return fail(std::string(uniform ? "/arm/link_length" : "/arm/links") + ": the arm is " + describe(total) +
                " m long, longer than " + describe(kMaxSceneExtent) + " m");
  POSTURELAB_CHECK(checkNonNegative(arm.definition.gravity, "/arm/gravity"));
  POSTURELAB_CHECK(checkRange(arm.definition.gravity, 0.0, kMaxGravity, "/arm/gravity", "m/s^2"));
  POSTURELAB_CHECK(checkPoint(arm.base, "/arm/base"));
  if (arm.width) POSTURELAB_CHECK(checkLength(*arm.width, "/arm/width"));
  return std::monostate{};
}

Result<std::monostate> validatePath(const ScenePath& path) {
  const auto& waypoints = path.waypoints;
  if (waypoints.size() < 2)
    return fail("/path/waypoints: needs at least 2 waypoints (got " + std::to_string(waypoints.size()) + ")");
  if (waypoints.size() > static_cast<std::size_t>(kMaxSceneLinks))
    return fail("/path/waypoints: at most " + std::to_string(kMaxSceneLinks) + " waypoints (got " +
                std::to_string(waypoints.size()) + ")");
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      const std::string at = "/path/waypoints/" + std::to_string(k) + "/" + std::to_string(j);
      if (!finite(waypoints[k][j])) return fail(at + ": must be finite (got " + describe(waypoints[k][j]) + ")");
      POSTURELAB_CHECK(checkRange(waypoints[k][j], -kMaxPostureMagnitude, kMaxPostureMagnitude, at, "rad"));
    }
    if (k > 0 && (waypoints[k] - waypoints[k - 1]).norm() < kMinWaypointSpacing)
      return fail("/path/waypoints/" + std::to_string(k) + ": same posture as waypoint " + std::to_string(k - 1) +
                  " (consecutive waypoints must differ by at least " + describe(kMinWaypointSpacing) + " rad)");
  }
  return std::monostate{};
}

Result<std::monostate> validateGain(const GainValue& gain, std::size_t n, const std::string& pointer) {
  auto check = [](double value, const std::string& at) -> Result<std::monostate> {
    POSTURELAB_CHECK(checkNonNegative(value, at));
    return checkRange(value, 0.0, kMaxGain, at, "");
  };
  if (const auto* number = std::get_if<double>(&gain)) return check(*number, pointer);
  const auto& values = std::get<std::vector<double>>(gain);
  if (values.size() != n)
    return fail(pointer + ": expected " + std::to_string(n) + " numbers (one per link), got " +
                std::to_string(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) POSTURELAB_CHECK(check(values[i], pointer + "/" + std::to_string(i)));
  return std::monostate{};
}

Result<std::monostate> validateObstacle(const Obstacle& obstacle, const std::string& at) {
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) {
    POSTURELAB_CHECK(checkPoint(circle->center, at + "/center"));
    return checkLength(circle->radius, at + "/radius");
  }
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
    POSTURELAB_CHECK(checkPoint(box->center, at + "/center"));
    POSTURELAB_CHECK(checkLength(box->size.x(), at + "/size/0"));
    POSTURELAB_CHECK(checkLength(box->size.y(), at + "/size/1"));
    if (!finite(box->angle)) return fail(at + "/angle: must be finite (got " + describe(box->angle) + ")");
    POSTURELAB_CHECK(checkRange(box->angle, -kMaxPostureMagnitude, kMaxPostureMagnitude, at + "/angle", "rad"));
    return std::monostate{};
  }
  const auto& points = std::get<PolygonObstacle>(obstacle.shape).points;
  if (points.size() < 3)
    return fail(at + "/points: a polygon needs at least 3 points (got " + std::to_string(points.size()) + ")");
  if (points.size() > static_cast<std::size_t>(kMaxPolygonPoints))
    return fail(at + "/points: at most " + std::to_string(kMaxPolygonPoints) + " points (got " +
                std::to_string(points.size()) + ")");
  for (std::size_t k = 0; k < points.size(); ++k) POSTURELAB_CHECK(checkPoint(points[k], at + "/points/" + std::to_string(k)));
  // Simple polygon: no two non-adjacent edges touch, no adjacent edges fold back on each other.
  const std::size_t m = points.size();
  for (std::size_t i = 0; i < m; ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % m];
    if (a == b) return fail(at + "/points/" + std::to_string((i + 1) % m) + ": repeats the point before it");
    for (std::size_t j = i + 1; j < m; ++j) {
      const auto& c = points[j];
      const auto& d = points[(j + 1) % m];
      const bool adjacent = j == i + 1 || (i == 0 && j == m - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they must not overlap along a line.
        const auto& shared = j == i + 1 ? b : a;
        const auto& p = j == i + 1 ? a : b;
        const auto& q = j == i + 1 ? d : c;
        if (cross(shared, p, q) == 0.0 && (p - shared).dot(q - shared) > 0.0)
          return fail(at + "/points: self-intersecting polygon (edges " + std::to_string(i) + " and " +
                      std::to_string(j) + " overlap)");
        continue;
      }
      if (segmentsTouch(a, b, c, d))
        return fail(at + "/points: self-intersecting polygon (edges " + std::to_string(i) + " and " +
                    std::to_string(j) + " cross)");
    }
  }
  const double area = 0.5 * std::abs(twiceSignedArea(points));
  if (!(area > kMinPolygonArea))
    return fail(at + "/points: polygon has zero area (" + describe(area) + " m^2)");
  return std::monostate{};
}

}  // namespace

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

Result<Eigen::VectorXd> resolveGain(const GainValue& gain, int n, const std::string& pointer) {
  if (const auto* number = std::get_if<double>(&gain)) return Eigen::VectorXd::Constant(n, *number).eval();
  const auto& values = std::get<std::vector<double>>(gain);
  if (static_cast<int>(values.size()) != n)
    return fail(pointer + ": expected " + std::to_string(n) + " numbers (one per link), got " +
                std::to_string(values.size()));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), n).eval();
}

Result<ControllerSettings> Scene::controllerSettings() const {
  auto kp = resolveGain(controller.kp, links(), "/controller/kp");
  if (!kp) return kp.failure();
  auto kv = resolveGain(controller.kv, links(), "/controller/kv");
  if (!kv) return kv.failure();
  ControllerSettings settings;
  settings.type = controller.type;
  settings.kp = std::move(*kp);
  settings.kv = std::move(*kv);
  return settings;
}

Result<std::monostate> validateScene(const Scene& scene) {
  POSTURELAB_CHECK(validateArm(scene.arm));
  POSTURELAB_CHECK(validatePath(scene.path));
  POSTURELAB_CHECK(checkPositive(scene.timing.duration, "/timing/duration"));
  POSTURELAB_CHECK(checkRange(scene.timing.duration, 0.0, kMaxSceneDuration, "/timing/duration", "s"));
  if (!finite(scene.timing.accelFraction) || scene.timing.accelFraction <= 0.0 || scene.timing.accelFraction > 0.5)
    return fail("/timing/accel_fraction: must be in (0, 0.5] (got " + describe(scene.timing.accelFraction) + ")");
  const auto n = scene.arm.definition.links.size();
  POSTURELAB_CHECK(validateGain(scene.controller.kp, n, "/controller/kp"));
  POSTURELAB_CHECK(validateGain(scene.controller.kv, n, "/controller/kv"));
  const double dt = scene.simulation.dt;
  if (!finite(dt) || dt <= 0.0 || dt > scene.timing.duration)
    return fail("/simulation/dt: must be > 0 and <= the duration " + describe(scene.timing.duration) + " s (got " +
                describe(dt) + ")");
  if (scene.timing.duration / dt > kMaxSceneSteps)
    return fail("/simulation/dt: duration / dt = " + describe(scene.timing.duration / dt) + " steps, more than " +
                describe(kMaxSceneSteps));
  if (scene.simulation.substeps < 1 || scene.simulation.substeps > kMaxSubsteps)
    return fail("/simulation/substeps: must be between 1 and " + std::to_string(kMaxSubsteps) + " (got " +
                std::to_string(scene.simulation.substeps) + ")");
  POSTURELAB_CHECK(checkPositive(scene.plantModel.massScale, "/plant_model/mass_scale"));
  POSTURELAB_CHECK(checkRange(scene.plantModel.massScale, 1.0 / kMaxMassScale, kMaxMassScale,
                              "/plant_model/mass_scale", ""));
  POSTURELAB_CHECK(checkNonNegative(scene.plantModel.tipPayload, "/plant_model/tip_payload"));
  POSTURELAB_CHECK(checkRange(scene.plantModel.tipPayload, 0.0, kMaxSceneMass, "/plant_model/tip_payload", "kg"));
  if (scene.obstacles.size() > static_cast<std::size_t>(kMaxSceneObstacles))
    return fail("/obstacles: at most " + std::to_string(kMaxSceneObstacles) + " obstacles (got " +
                std::to_string(scene.obstacles.size()) + ")");
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    POSTURELAB_CHECK(validateObstacle(scene.obstacles[k], "/obstacles/" + std::to_string(k)));
  // What a run builds from the scene must build: the bounds above make these hold; checking
  // them here keeps validation the one place that says no ("every check lives in validation").
  if (auto model = scene.armModel(); !model) return fail("/arm: " + model.error());
  if (auto model = scene.plantArmModel(); !model) return fail("/plant_model: " + model.error());
  return std::monostate{};
}

Result<std::monostate> checkPostureMagnitude(const Posture& lambda, const std::string& what) {
  static constexpr const char* kNames[] = {"a1", "a2", "alpha0"};
  for (int j = 0; j < 3; ++j)
    if (auto ok = checkRange(lambda[j], -kMaxPostureMagnitude, kMaxPostureMagnitude,
                             what + " " + kNames[j], "rad");
        !ok)
      return ok;
  return std::monostate{};
}

Result<std::monostate> checkSceneLength(double length, const std::string& what) {
  return checkRange(length, kMinSceneLength, kMaxSceneExtent, what, "m");
}

Result<std::monostate> checkSceneCoordinate(double x, const std::string& what) {
  return checkRange(x, -kMaxSceneExtent, kMaxSceneExtent, what, "m");
}

}  // namespace posturelab
