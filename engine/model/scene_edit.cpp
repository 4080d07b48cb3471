// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/scene_edit.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace posturelab {

namespace {

template <class... Visitors>
struct Overloaded : Visitors... {
  using Visitors::operator()...;
};
template <class... Visitors>
Overloaded(Visitors...) -> Overloaded<Visitors...>;

/// `limit` (a number or one per joint, checked by checkSceneEdit) with joint `joint`'s entry
/// set to `value`: a number becomes an array of `n` copies first.
void setJointLimit(GainValue& limit, int n, int joint, double value) {
  if (const double* every = std::get_if<double>(&limit)) limit = std::vector<double>(static_cast<std::size_t>(n), *every);
  std::get<std::vector<double>>(limit).at(static_cast<std::size_t>(joint)) = value;
}

}  // namespace

std::optional<SceneFault> checkSceneEdit(const Scene& scene, const SceneEdit& change) {
  const ModelPath count{SceneField::LinkCount, std::nullopt, std::nullopt, std::nullopt};
  if (const auto* edit = std::get_if<edit::SetLinkCount>(&change)) {
    if (edit->links < 1 || edit->links > kMaxSceneLinks)
      return SceneFault{count, "the number of links must be between 1 and " + std::to_string(kMaxSceneLinks) +
                                   " (got " + std::to_string(edit->links) + ")"};
    if (scene.arm.definition.links.empty()) return SceneFault{count, "the scene has no link to copy"};
  }
  // A joint's limit: a joint of the arm, and a limit to change.
  const auto jointLimit = [&](SceneField field, int joint, const std::optional<GainValue>& limit,
                              const char* what) -> std::optional<SceneFault> {
    const ModelPath whole{field, std::nullopt, std::nullopt, std::nullopt};
    if (joint < 0 || joint >= scene.links())
      return SceneFault{whole, "there is no joint " + std::to_string(joint + 1) + " (the arm has " +
                                   std::to_string(scene.links()) + ")"};
    if (!limit)
      return SceneFault{whole, std::string("the arm has no ") + what + " to set per joint; set one for every joint first"};
    if (const auto* each = std::get_if<std::vector<double>>(&*limit); each && each->size() != scene.arm.definition.links.size())
      return SceneFault{whole, "has " + std::to_string(each->size()) + " entries for " + std::to_string(scene.links()) + " joints"};
    return std::nullopt;
  };
  if (const auto* edit = std::get_if<edit::SetJointTorqueLimit>(&change))
    return jointLimit(SceneField::TorqueLimit, edit->joint, scene.arm.torqueLimit, "torque limit");
  if (const auto* edit = std::get_if<edit::SetJointSpeedLimit>(&change))
    return jointLimit(SceneField::SpeedLimit, edit->joint, scene.arm.speedLimit, "speed limit");
  return std::nullopt;
}

Scene withSceneEdit(const Scene& scene, const SceneEdit& change) {
  Scene edited = scene;
  auto& links = edited.arm.definition.links;
  std::visit(Overloaded{
                 [&](const edit::SetControllerType& e) { edited.controller.type = e.type; },
                 [&](const edit::SetGain& e) {
                   (e.gain == Gain::Kp ? edited.controller.kp : edited.controller.kv) = e.value;
                 },
                 [&](const edit::SetTimingProfile& e) { edited.timing.profile = e.profile; },
                 [&](const edit::SetDuration& e) { edited.timing.duration = e.seconds; },
                 [&](const edit::SetInterpolation& e) { edited.path.interpolation = e.interpolation; },
                 [&](const edit::SetTimeStep& e) { edited.simulation.dt = e.seconds; },
                 [&](const edit::SetIntegrator& e) { edited.simulation.integrator = e.integrator; },
                 [&](const edit::SetPlant& e) { edited.simulation.plant = e.plant; },
                 [&](const edit::SetLinkCount& e) {
                   const LinkDefinition first = links.front();
                   links.assign(static_cast<std::size_t>(e.links), first);
                 },
                 [&](const edit::SetLinkLength& e) {
                   for (LinkDefinition& link : links) link.length = e.metres;
                 },
                 [&](const edit::SetLinkMass& e) {
                   for (LinkDefinition& link : links) link.mass = e.kilograms;
                 },
                 [&](const edit::SetGravity& e) { edited.arm.definition.gravity = e.acceleration; },
                 [&](const edit::SetTorqueLimit& e) {
                   edited.arm.torqueLimit = e.newtonMetres == 0.0 ? std::nullopt : std::optional<GainValue>(e.newtonMetres);
                 },
                 [&](const edit::SetSpeedLimit& e) {
                   edited.arm.speedLimit =
                       e.radiansPerSecond == 0.0 ? std::nullopt : std::optional<GainValue>(e.radiansPerSecond);
                 },
                 [&](const edit::SetJointTorqueLimit& e) {
                   setJointLimit(edited.arm.torqueLimit.value(), edited.links(), e.joint, e.newtonMetres);
                 },
                 [&](const edit::SetJointSpeedLimit& e) {
                   setJointLimit(edited.arm.speedLimit.value(), edited.links(), e.joint, e.radiansPerSecond);
                 },
                 [&](const edit::SetTorqueFraction& e) { edited.timing.torqueFraction = e.fraction; },
             },
             change);
  return edited;
}

bool sameSetting(const SceneEdit& a, const SceneEdit& b) {
  if (a.index() != b.index()) return false;
  if (const auto* gainA = std::get_if<edit::SetGain>(&a)) return gainA->gain == std::get<edit::SetGain>(b).gain;
  if (const auto* torqueA = std::get_if<edit::SetJointTorqueLimit>(&a))
    return torqueA->joint == std::get<edit::SetJointTorqueLimit>(b).joint;
  if (const auto* speedA = std::get_if<edit::SetJointSpeedLimit>(&a))
    return speedA->joint == std::get<edit::SetJointSpeedLimit>(b).joint;
  return true;
}

bool editsPath(const SceneEdit& change) { return std::holds_alternative<edit::SetInterpolation>(change); }

}  // namespace posturelab
