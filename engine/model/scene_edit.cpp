// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/scene_edit.hpp"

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

Result<Scene> applySceneEdit(const Scene& scene, const SceneEdit& change) {
  if (const auto* count = std::get_if<edit::SetLinkCount>(&change)) {
    if (count->links < 1 || count->links > kMaxSceneLinks)
      return fail("/arm/links: the number of links must be between 1 and " + std::to_string(kMaxSceneLinks) +
                  " (got " + std::to_string(count->links) + ")");
    if (scene.arm.definition.links.empty()) return fail("/arm/links: the scene has no link to copy");
  }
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
             },
             change);
  if (auto valid = validateScene(edited); !valid) return valid.failure();
  return edited;
}

std::string editPointer(const SceneEdit& change) {
  return std::visit(Overloaded{
                        [](const edit::SetControllerType&) { return std::string("/controller/type"); },
                        [](const edit::SetGain& e) {
                          return std::string(e.gain == Gain::Kp ? "/controller/kp" : "/controller/kv");
                        },
                        [](const edit::SetTimingProfile&) { return std::string("/timing/profile"); },
                        [](const edit::SetDuration&) { return std::string("/timing/duration"); },
                        [](const edit::SetInterpolation&) { return std::string("/path/interpolation"); },
                        [](const edit::SetTimeStep&) { return std::string("/simulation/dt"); },
                        [](const edit::SetIntegrator&) { return std::string("/simulation/integrator"); },
                        [](const edit::SetPlant&) { return std::string("/simulation/plant"); },
                        [](const edit::SetLinkCount&) { return std::string("/arm/links"); },
                        [](const edit::SetLinkLength&) { return std::string("/arm/link_length"); },
                        [](const edit::SetLinkMass&) { return std::string("/arm/link_mass"); },
                        [](const edit::SetGravity&) { return std::string("/arm/gravity"); },
                    },
                    change);
}

bool sameSetting(const SceneEdit& a, const SceneEdit& b) { return editPointer(a) == editPointer(b); }

bool editsPath(const SceneEdit& change) { return std::holds_alternative<edit::SetInterpolation>(change); }

}  // namespace posturelab
