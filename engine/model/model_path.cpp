// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/model_path.hpp"

namespace posturelab {
namespace {

/// "<what> <index + 1>", the 1-based numbering of links, joints, waypoints and obstacles.
std::string numbered(const char* what, const std::optional<std::size_t>& index) {
  return std::string(what) + " " + std::to_string(index.value_or(0) + 1);
}

/// " <name of component axis>", or nothing.
std::string axisName(const std::optional<int>& axis, const char* const (&names)[3]) {
  if (!axis || *axis < 0 || *axis > 2) return "";
  return std::string(" ") + names[*axis];
}

}  // namespace

std::string describePath(const ModelPath& path) {
  static constexpr const char* kXy[3] = {"x", "y", "z"};
  static constexpr const char* kPosture[3] = {"a1", "a2", "alpha0"};
  static constexpr const char* kSize[3] = {"width", "height", "depth"};
  const auto& i = path.index;
  switch (path.field) {
    case SceneField::LinkCount: return "number of links";
    case SceneField::LinkLength: return numbered("link", i) + " length";
    case SceneField::LinkMass: return numbered("link", i) + " mass";
    case SceneField::LinkInertia: return numbered("link", i) + " inertia";
    case SceneField::LinkFriction: return numbered("joint", i) + " friction";
    case SceneField::LinkComOffset: return numbered("link", i) + " centre of mass";
    case SceneField::ArmLength: return "arm length";
    case SceneField::Arm: return "arm";
    case SceneField::Gravity: return "gravity";
    case SceneField::Base: return "base" + axisName(path.axis, kXy);
    case SceneField::Width: return "link width";
    case SceneField::TorqueLimit: return i ? numbered("torque limit of joint", i) : "torque limit";
    case SceneField::SpeedLimit: return i ? numbered("speed limit of joint", i) : "speed limit";
    case SceneField::Waypoints: return "waypoints";
    case SceneField::Waypoint: return numbered("waypoint", i) + axisName(path.axis, kPosture);
    case SceneField::Duration: return "duration";
    case SceneField::AccelFraction: return "acceleration fraction";
    case SceneField::Profile: return "timing profile";
    case SceneField::TorqueFraction: return "torque fraction";
    case SceneField::Kp: return i ? numbered("kp of joint", i) : "kp";
    case SceneField::Kv: return i ? numbered("kv of joint", i) : "kv";
    case SceneField::TimeStep: return "time step";
    case SceneField::Substeps: return "substeps";
    case SceneField::MassScale: return "plant mass scale";
    case SceneField::TipPayload: return "tip payload";
    case SceneField::PlantArm: return "plant arm";
    case SceneField::Obstacles: return "obstacles";
    case SceneField::ObstacleCenter: return numbered("obstacle", i) + " centre" + axisName(path.axis, kXy);
    case SceneField::ObstacleRadius: return numbered("obstacle", i) + " radius";
    case SceneField::ObstacleSize: return numbered("obstacle", i) + axisName(path.axis, kSize);
    case SceneField::ObstacleAngle: return numbered("obstacle", i) + " angle";
    case SceneField::ObstaclePoints:
      if (!path.vertex) return numbered("obstacle", i) + " points";
      return numbered("obstacle", i) + " " + numbered("point", path.vertex) + axisName(path.axis, kXy);
  }
  return "scene";
}

}  // namespace posturelab
