// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/scene_check.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "posturelab/model/scene.hpp"

namespace posturelab {
namespace {

using Fault = std::optional<SceneFault>;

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

ModelPath at(SceneField field) { return ModelPath{field, std::nullopt, std::nullopt, std::nullopt}; }
ModelPath at(SceneField field, std::size_t index) { return ModelPath{field, index, std::nullopt, std::nullopt}; }
/// `path` narrowed to component `axis`.
ModelPath component(ModelPath path, int axis) {
  path.axis = axis;
  return path;
}

/// Why `value` is not in [lo, hi] (finite), with the range and the unit; nullopt when it is.
std::optional<std::string> outOfRange(double value, double lo, double hi, const char* unit) {
  if (!finite(value) || value < lo || value > hi)
    return "must be between " + describe(lo) + " and " + describe(hi) +
           (*unit ? std::string(" ") + unit : std::string()) + " (got " + describe(value) + ")";
  return std::nullopt;
}

Fault checkRange(double value, double lo, double hi, const ModelPath& where, const char* unit) {
  if (auto reason = outOfRange(value, lo, hi, unit)) return SceneFault{where, std::move(*reason)};
  return std::nullopt;
}

Fault checkPositive(double value, const ModelPath& where) {
  if (!finite(value) || value <= 0.0) return SceneFault{where, "must be a finite number > 0 (got " + describe(value) + ")"};
  return std::nullopt;
}

Fault checkNonNegative(double value, const ModelPath& where) {
  if (!finite(value) || value < 0.0) return SceneFault{where, "must be a finite number >= 0 (got " + describe(value) + ")"};
  return std::nullopt;
}

Fault checkFinite(double value, const ModelPath& where) {
  if (!finite(value)) return SceneFault{where, "must be finite (got " + describe(value) + ")"};
  return std::nullopt;
}

#define POSTURELAB_CHECK(expression)        \
  do {                                      \
    if (Fault fault = (expression)) return fault; \
  } while (false)

Fault checkLength(double value, const ModelPath& where) {
  POSTURELAB_CHECK(checkPositive(value, where));
  return checkRange(value, kMinSceneLength, kMaxSceneExtent, where, "m");
}

/// Both components finite, then both within the scene's extent.
Fault checkPoint(const Eigen::Vector2d& value, const ModelPath& where) {
  for (int j = 0; j < 2; ++j) POSTURELAB_CHECK(checkFinite(value[j], component(where, j)));
  for (int j = 0; j < 2; ++j)
    POSTURELAB_CHECK(checkRange(value[j], -kMaxSceneExtent, kMaxSceneExtent, component(where, j), "m"));
  return std::nullopt;
}

Fault checkLink(const LinkDefinition& link, std::size_t i) {
  POSTURELAB_CHECK(checkLength(link.length, at(SceneField::LinkLength, i)));
  POSTURELAB_CHECK(checkPositive(link.mass, at(SceneField::LinkMass, i)));
  POSTURELAB_CHECK(checkRange(link.mass, kMinLinkMass, kMaxSceneMass, at(SceneField::LinkMass, i), "kg"));
  if (link.inertia) {
    POSTURELAB_CHECK(checkPositive(*link.inertia, at(SceneField::LinkInertia, i)));
    POSTURELAB_CHECK(checkRange(*link.inertia, kMinLinkInertia, kMaxLinkInertia, at(SceneField::LinkInertia, i), "kg*m^2"));
  }
  POSTURELAB_CHECK(checkNonNegative(link.friction, at(SceneField::LinkFriction, i)));
  POSTURELAB_CHECK(checkRange(link.friction, 0.0, kMaxFriction, at(SceneField::LinkFriction, i), "N*m*s/rad"));
  if (link.comOffset && (!finite(*link.comOffset) || *link.comOffset < 0.0 || *link.comOffset > link.length))
    return SceneFault{at(SceneField::LinkComOffset, i), "must lie on the link, in [0, length " + describe(link.length) +
                                                            "] (got " + describe(*link.comOffset) + ")"};
  return std::nullopt;
}

Fault checkArm(const SceneArm& arm) {
  const auto& links = arm.definition.links;
  const auto n = links.size();
  if (n < 1 || n > static_cast<std::size_t>(kMaxSceneLinks))
    return SceneFault{at(SceneField::LinkCount), "the number of links must be between 1 and " +
                                                     std::to_string(kMaxSceneLinks) + " (got " + std::to_string(n) + ")"};
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    total += links[i].length;
    POSTURELAB_CHECK(checkLink(links[i], i));
  }
  if (total > kMaxSceneExtent)
    return SceneFault{at(SceneField::ArmLength), "the arm is " + describe(total) + " m long, longer than " +
                                                     describe(kMaxSceneExtent) + " m"};
  POSTURELAB_CHECK(checkNonNegative(arm.definition.gravity, at(SceneField::Gravity)));
  POSTURELAB_CHECK(checkRange(arm.definition.gravity, 0.0, kMaxGravity, at(SceneField::Gravity), "m/s^2"));
  POSTURELAB_CHECK(checkPoint(arm.base, at(SceneField::Base)));
  if (arm.width) POSTURELAB_CHECK(checkLength(*arm.width, at(SceneField::Width)));
  return std::nullopt;
}

Fault checkPath(const ScenePath& path) {
  const auto& waypoints = path.waypoints;
  if (waypoints.size() < 2)
    return SceneFault{at(SceneField::Waypoints), "needs at least 2 waypoints (got " + std::to_string(waypoints.size()) + ")"};
  if (waypoints.size() > static_cast<std::size_t>(kMaxSceneLinks))
    return SceneFault{at(SceneField::Waypoints), "at most " + std::to_string(kMaxSceneLinks) + " waypoints (got " +
                                                     std::to_string(waypoints.size()) + ")"};
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      const ModelPath where = component(at(SceneField::Waypoint, k), j);
      POSTURELAB_CHECK(checkFinite(waypoints[k][j], where));
      POSTURELAB_CHECK(checkRange(waypoints[k][j], -kMaxPostureMagnitude, kMaxPostureMagnitude, where, "rad"));
    }
    if (k > 0 && (waypoints[k] - waypoints[k - 1]).norm() < kMinWaypointSpacing)
      return SceneFault{at(SceneField::Waypoint, k), "same posture as waypoint " + std::to_string(k - 1) +
                                                         " (consecutive waypoints must differ by at least " +
                                                         describe(kMinWaypointSpacing) + " rad)"};
  }
  return std::nullopt;
}

/// One number for every joint or exactly n numbers, each passing `check`.
template <class Check>
Fault checkPerJoint(const GainValue& value, std::size_t n, SceneField field, Check check) {
  if (const auto* number = std::get_if<double>(&value)) return check(*number, at(field));
  const auto& values = std::get<std::vector<double>>(value);
  if (values.size() != n)
    return SceneFault{at(field), "expected " + std::to_string(n) + " numbers (one per link), got " +
                                     std::to_string(values.size())};
  for (std::size_t i = 0; i < values.size(); ++i) POSTURELAB_CHECK(check(values[i], at(field, i)));
  return std::nullopt;
}

Fault checkGain(const GainValue& gain, std::size_t n, SceneField field) {
  return checkPerJoint(gain, n, field, [](double value, const ModelPath& where) -> Fault {
    POSTURELAB_CHECK(checkNonNegative(value, where));
    return checkRange(value, 0.0, kMaxGain, where, "");
  });
}

/// A motor limit (torque [N·m] or speed [rad/s]): every entry > 0, finite and at most kMaxMotorLimit.
Fault checkMotorLimit(const std::optional<GainValue>& limit, std::size_t n, SceneField field, const char* unit) {
  if (!limit) return std::nullopt;
  return checkPerJoint(*limit, n, field, [unit](double value, const ModelPath& where) -> Fault {
    POSTURELAB_CHECK(checkPositive(value, where));
    return checkRange(value, 0.0, kMaxMotorLimit, where, unit);
  });
}

/// The timing: duration, the trapezoidal fraction, and what the time-optimal profile needs
/// (a limit to be fastest within, f ∈ (0, 1], no joint friction: the retimer's torque is
/// quadratic in ż only without it).
Fault checkTiming(const Scene& scene) {
  const SceneTiming& timing = scene.timing;
  POSTURELAB_CHECK(checkPositive(timing.duration, at(SceneField::Duration)));
  POSTURELAB_CHECK(checkRange(timing.duration, 0.0, kMaxSceneDuration, at(SceneField::Duration), "s"));
  if (!finite(timing.accelFraction) || timing.accelFraction <= 0.0 || timing.accelFraction > 0.5)
    return SceneFault{at(SceneField::AccelFraction), "must be in (0, 0.5] (got " + describe(timing.accelFraction) + ")"};
  if (!finite(timing.torqueFraction) || timing.torqueFraction <= 0.0 || timing.torqueFraction > 1.0)
    return SceneFault{at(SceneField::TorqueFraction), "must be in (0, 1] (got " + describe(timing.torqueFraction) + ")"};
  if (timing.profile != TimingProfile::TimeOptimal) return std::nullopt;
  if (!scene.arm.torqueLimit && !scene.arm.speedLimit)
    return SceneFault{at(SceneField::Profile),
                      "\"time-optimal\" needs /arm/torque_limit (or /arm/speed_limit): the fastest timing within which limits?"};
  const auto& links = scene.arm.definition.links;
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].friction != 0.0)
      return SceneFault{at(SceneField::Profile), "\"time-optimal\" does not model joint friction yet (joint " +
                                                     std::to_string(i + 1) + " has " + describe(links[i].friction) +
                                                     " N*m*s/rad): set friction to 0 or choose another profile"};
  return std::nullopt;
}

/// A simple polygon: no two non-adjacent edges touch, no adjacent edges fold back on each other.
Fault checkPolygon(const std::vector<Eigen::Vector2d>& points, std::size_t k) {
  const ModelPath whole = at(SceneField::ObstaclePoints, k);
  auto vertex = [&](std::size_t p) {
    ModelPath path = whole;
    path.vertex = p;
    return path;
  };
  if (points.size() < 3)
    return SceneFault{whole, "a polygon needs at least 3 points (got " + std::to_string(points.size()) + ")"};
  if (points.size() > static_cast<std::size_t>(kMaxPolygonPoints))
    return SceneFault{whole, "at most " + std::to_string(kMaxPolygonPoints) + " points (got " +
                                 std::to_string(points.size()) + ")"};
  for (std::size_t p = 0; p < points.size(); ++p) POSTURELAB_CHECK(checkPoint(points[p], vertex(p)));
  const std::size_t m = points.size();
  for (std::size_t i = 0; i < m; ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % m];
    if (a == b) return SceneFault{vertex((i + 1) % m), "repeats the point before it"};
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
          return SceneFault{whole, "self-intersecting polygon (edges " + std::to_string(i) + " and " +
                                       std::to_string(j) + " overlap)"};
        continue;
      }
      if (segmentsTouch(a, b, c, d))
        return SceneFault{whole, "self-intersecting polygon (edges " + std::to_string(i) + " and " +
                                     std::to_string(j) + " cross)"};
    }
  }
  const double area = 0.5 * std::abs(twiceSignedArea(points));
  if (!(area > kMinPolygonArea)) return SceneFault{whole, "polygon has zero area (" + describe(area) + " m^2)"};
  return std::nullopt;
}

Fault checkObstacle(const Obstacle& obstacle, std::size_t k) {
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle.shape)) {
    POSTURELAB_CHECK(checkPoint(circle->center, at(SceneField::ObstacleCenter, k)));
    return checkLength(circle->radius, at(SceneField::ObstacleRadius, k));
  }
  if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
    POSTURELAB_CHECK(checkPoint(box->center, at(SceneField::ObstacleCenter, k)));
    POSTURELAB_CHECK(checkLength(box->size.x(), component(at(SceneField::ObstacleSize, k), 0)));
    POSTURELAB_CHECK(checkLength(box->size.y(), component(at(SceneField::ObstacleSize, k), 1)));
    POSTURELAB_CHECK(checkFinite(box->angle, at(SceneField::ObstacleAngle, k)));
    return checkRange(box->angle, -kMaxPostureMagnitude, kMaxPostureMagnitude, at(SceneField::ObstacleAngle, k), "rad");
  }
  return checkPolygon(std::get<PolygonObstacle>(obstacle.shape).points, k);
}

}  // namespace

std::optional<SceneFault> checkScene(const Scene& scene) {
  POSTURELAB_CHECK(checkArm(scene.arm));
  POSTURELAB_CHECK(checkPath(scene.path));
  const auto n = scene.arm.definition.links.size();
  POSTURELAB_CHECK(checkMotorLimit(scene.arm.torqueLimit, n, SceneField::TorqueLimit, "N*m"));
  POSTURELAB_CHECK(checkMotorLimit(scene.arm.speedLimit, n, SceneField::SpeedLimit, "rad/s"));
  POSTURELAB_CHECK(checkTiming(scene));
  POSTURELAB_CHECK(checkGain(scene.controller.kp, n, SceneField::Kp));
  POSTURELAB_CHECK(checkGain(scene.controller.kv, n, SceneField::Kv));
  const double dt = scene.simulation.dt;
  if (!finite(dt) || dt <= 0.0 || dt > scene.timing.duration)
    return SceneFault{at(SceneField::TimeStep), "must be > 0 and <= the duration " + describe(scene.timing.duration) +
                                                    " s (got " + describe(dt) + ")"};
  if (scene.timing.duration / dt > kMaxSceneSteps)
    return SceneFault{at(SceneField::TimeStep), "duration / dt = " + describe(scene.timing.duration / dt) +
                                                    " steps, more than " + describe(kMaxSceneSteps)};
  if (scene.simulation.substeps < 1 || scene.simulation.substeps > kMaxSubsteps)
    return SceneFault{at(SceneField::Substeps), "must be between 1 and " + std::to_string(kMaxSubsteps) + " (got " +
                                                    std::to_string(scene.simulation.substeps) + ")"};
  POSTURELAB_CHECK(checkPositive(scene.plantModel.massScale, at(SceneField::MassScale)));
  POSTURELAB_CHECK(checkRange(scene.plantModel.massScale, 1.0 / kMaxMassScale, kMaxMassScale, at(SceneField::MassScale), ""));
  POSTURELAB_CHECK(checkNonNegative(scene.plantModel.tipPayload, at(SceneField::TipPayload)));
  POSTURELAB_CHECK(checkRange(scene.plantModel.tipPayload, 0.0, kMaxSceneMass, at(SceneField::TipPayload), "kg"));
  if (scene.obstacles.size() > static_cast<std::size_t>(kMaxSceneObstacles))
    return SceneFault{at(SceneField::Obstacles), "at most " + std::to_string(kMaxSceneObstacles) + " obstacles (got " +
                                                     std::to_string(scene.obstacles.size()) + ")"};
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) POSTURELAB_CHECK(checkObstacle(scene.obstacles[k], k));
  // What a run builds from the scene must build: the bounds above make these hold; checking
  // them here keeps this check the one place that says no.
  if (auto model = scene.armModel(); !model) return SceneFault{at(SceneField::Arm), model.error()};
  if (auto model = scene.plantArmModel(); !model) return SceneFault{at(SceneField::PlantArm), model.error()};
  return std::nullopt;
}

Result<std::monostate> validateScene(const Scene& scene) {
  if (auto fault = checkScene(scene)) return fail(describePath(fault->where) + ": " + fault->reason);
  return std::monostate{};
}

Result<std::monostate> checkPostureMagnitude(const Posture& lambda, const std::string& what) {
  static constexpr const char* kNames[] = {"a1", "a2", "alpha0"};
  for (int j = 0; j < 3; ++j)
    if (auto reason = outOfRange(lambda[j], -kMaxPostureMagnitude, kMaxPostureMagnitude, "rad"))
      return fail(what + " " + kNames[j] + ": " + *reason);
  return std::monostate{};
}

Result<std::monostate> checkSceneLength(double length, const std::string& what) {
  if (auto reason = outOfRange(length, kMinSceneLength, kMaxSceneExtent, "m")) return fail(what + ": " + *reason);
  return std::monostate{};
}

Result<std::monostate> checkSceneCoordinate(double x, const std::string& what) {
  if (auto reason = outOfRange(x, -kMaxSceneExtent, kMaxSceneExtent, "m")) return fail(what + ": " + *reason);
  return std::monostate{};
}

}  // namespace posturelab
