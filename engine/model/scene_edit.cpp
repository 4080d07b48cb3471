// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/scene_edit.hpp"

#include <type_traits>

namespace posturelab {

namespace {

template <class... Visitors>
struct Overloaded : Visitors... {
  using Visitors::operator()...;
};
template <class... Visitors>
Overloaded(Visitors...) -> Overloaded<Visitors...>;

}  // namespace

std::optional<SceneFault> checkSceneEdit(const Scene& scene, const SceneEdit& change) {
  const ModelPath count{SceneField::LinkCount, std::nullopt, std::nullopt, std::nullopt};
  if (const auto* edit = std::get_if<edit::SetLinkCount>(&change)) {
    if (edit->links < 1 || edit->links > kMaxSceneLinks)
      return SceneFault{count, "the number of links must be between 1 and " + std::to_string(kMaxSceneLinks) +
                                   " (got " + std::to_string(edit->links) + ")"};
    if (scene.arm.definition.links.empty()) return SceneFault{count, "the scene has no link to copy"};
  }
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
                 [&](const edit::SetTorqueFraction& e) { edited.timing.torqueFraction = e.fraction; },
             },
             change);
  return edited;
}

bool sameSetting(const SceneEdit& a, const SceneEdit& b) {
  if (a.index() != b.index()) return false;
  const auto* gainA = std::get_if<edit::SetGain>(&a);
  const auto* gainB = std::get_if<edit::SetGain>(&b);
  return gainA == nullptr || gainA->gain == gainB->gain;
}

bool editsPath(const SceneEdit& change) { return std::holds_alternative<edit::SetInterpolation>(change); }

}  // namespace posturelab
