// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_validation.hpp"

#include "posturelab/model/scene_check.hpp"
#include "posturelab/sim/scene_timing.hpp"

namespace posturelab {
namespace {

std::string indexed(const std::string& pointer, const std::optional<std::size_t>& index) {
  return index ? pointer + "/" + std::to_string(*index) : pointer;
}

std::string withAxis(const std::string& pointer, const std::optional<int>& axis) {
  return axis ? pointer + "/" + std::to_string(*axis) : pointer;
}

/// "/arm/<countKey>" for links written as a count, else "/arm/links/i/<perLinkKey>".
std::string linkPointer(const ModelPath& path, bool asCount, const char* countKey, const char* perLinkKey) {
  if (asCount) return std::string("/arm/") + countKey;
  return indexed("/arm/links", path.index.value_or(0)) + "/" + perLinkKey;
}

std::string faultMessage(const SceneFault& fault, const SceneArm& arm, LinksForm form) {
  return jsonPointer(fault.where, arm, form) + ": " + fault.reason;
}

}  // namespace

std::string jsonPointer(const ModelPath& path, const SceneArm& arm, LinksForm form) {
  const auto& i = path.index;
  // Only a link's quantities depend on the form; the count is looked up only for them.
  auto asCount = [&] { return writesLinksAsCount(arm, form); };
  switch (path.field) {
    case SceneField::LinkCount: return "/arm/links";
    case SceneField::LinkLength: return linkPointer(path, asCount(), "link_length", "length");
    case SceneField::LinkMass: return linkPointer(path, asCount(), "link_mass", "mass");
    case SceneField::LinkInertia: return linkPointer(path, asCount(), "inertia", "inertia");
    case SceneField::LinkFriction: return linkPointer(path, asCount(), "friction", "friction");
    case SceneField::LinkComOffset: return linkPointer(path, false, "", "com_offset");
    case SceneField::ArmLength: return asCount() ? "/arm/link_length" : "/arm/links";
    case SceneField::Arm: return "/arm";
    case SceneField::Gravity: return "/arm/gravity";
    case SceneField::Base: return withAxis("/arm/base", path.axis);
    case SceneField::Width: return "/arm/width";
    case SceneField::TorqueLimit: return indexed("/arm/torque_limit", i);
    case SceneField::SpeedLimit: return indexed("/arm/speed_limit", i);
    case SceneField::Waypoints: return "/path/waypoints";
    case SceneField::Waypoint: return withAxis(indexed("/path/waypoints", i), path.axis);
    case SceneField::Duration: return "/timing/duration";
    case SceneField::AccelFraction: return "/timing/accel_fraction";
    case SceneField::Profile: return "/timing/profile";
    case SceneField::TorqueFraction: return "/timing/torque_fraction";
    case SceneField::Kp: return indexed("/controller/kp", i);
    case SceneField::Kv: return indexed("/controller/kv", i);
    case SceneField::TimeStep: return "/simulation/dt";
    case SceneField::Substeps: return "/simulation/substeps";
    case SceneField::MassScale: return "/plant_model/mass_scale";
    case SceneField::TipPayload: return "/plant_model/tip_payload";
    case SceneField::PlantArm: return "/plant_model";
    case SceneField::Obstacles: return "/obstacles";
    case SceneField::ObstacleCenter: return withAxis(indexed("/obstacles", i) + "/center", path.axis);
    case SceneField::ObstacleRadius: return indexed("/obstacles", i) + "/radius";
    case SceneField::ObstacleSize: return withAxis(indexed("/obstacles", i) + "/size", path.axis);
    case SceneField::ObstacleAngle: return indexed("/obstacles", i) + "/angle";
    case SceneField::ObstaclePoints:
      return withAxis(indexed(indexed("/obstacles", i) + "/points", path.vertex), path.axis);
  }
  return "(document)";
}

Result<std::monostate> validateSceneFile(const Scene& scene, const SceneFileForm& form) {
  if (auto fault = checkScene(scene)) return fail(faultMessage(*fault, scene.arm, form.links));
  return std::monostate{};
}

Result<std::monostate> validateSceneFile(const SceneFile& file) { return validateSceneFile(file.scene, file.form); }

Result<Scene> applySceneEdit(const SceneFile& file, const SceneEdit& edit) {
  if (auto fault = checkSceneEdit(file.scene, edit)) return fail(faultMessage(*fault, file.scene.arm, file.form.links));
  Scene edited = withSceneEdit(file.scene, edit);
  // Named as the file would hold the edited scene (an edit can make the links all equal).
  if (auto fault = checkScene(edited)) return fail(faultMessage(*fault, edited.arm, file.form.links));
  if (edited.timing.profile == TimingProfile::TimeOptimal) {
    // The time-optimal duration is the retimed T of the edited scene.
    auto resolved = withResolvedTiming(edited);
    if (!resolved) {
      const char* pointer = edited.arm.torqueLimit ? "/arm/torque_limit" : "/arm/speed_limit";
      return Failure{std::string(pointer) + ": " + resolved.error(), resolved.errorKind()};
    }
    return std::move(resolved).value();
  }
  return edited;
}

}  // namespace posturelab
