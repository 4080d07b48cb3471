// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Typed edits of one scene setting (what the workbench's properties panel changes), applied
/// and checked by the engine: the edited scene passes checkScene or the edit is refused with
/// checkScene's fault and nothing changes (the file layer names it: applySceneEdit,
/// engine/io/scene_validation.hpp). Everything the edit does not name stays as it was.

#include <optional>
#include <variant>

#include "posturelab/model/model_path.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// The two gains of the control laws.
enum class Gain { Kp, Kv };

/// One typed scene edit.
namespace edit {
struct SetControllerType { ControllerType type = ControllerType::Feedforward; };
/// One gain for every joint (a per-joint array becomes one number) [N·m/rad] or [N·m·s/rad]
/// (computed torque: [1/s²], [1/s]).
struct SetGain { Gain gain = Gain::Kp; double value = 0.0; };
struct SetTimingProfile { TimingProfile profile = TimingProfile::BangBang; };
struct SetDuration { double seconds = 0.0; };            ///< T [s]
struct SetInterpolation { PathInterpolation interpolation = PathInterpolation::CubicSpline; };
struct SetTimeStep { double seconds = 0.0; };            ///< dt [s]
struct SetIntegrator { IntegratorType integrator = IntegratorType::Euler; };
struct SetPlant { PlantType plant = PlantType::Rigid; };
/// n links, each a copy of link 1 (in [1, kMaxSceneLinks], checked before anything is sized).
struct SetLinkCount { int links = 1; };
struct SetLinkLength { double metres = 0.0; };           ///< every link's L [m]
struct SetLinkMass { double kilograms = 0.0; };          ///< every link's m [kg]
struct SetGravity { double acceleration = 0.0; };       ///< g along −y [m/s²]
}  // namespace edit

using SceneEdit =
    std::variant<edit::SetControllerType, edit::SetGain, edit::SetTimingProfile, edit::SetDuration,
                 edit::SetInterpolation, edit::SetTimeStep, edit::SetIntegrator, edit::SetPlant,
                 edit::SetLinkCount, edit::SetLinkLength, edit::SetLinkMass, edit::SetGravity>;

/// Why `edit` cannot be applied to `scene` at all: a link count out of [1, kMaxSceneLinks]
/// (checked before anything is sized) or no link to copy; nullopt when it can.
std::optional<SceneFault> checkSceneEdit(const Scene& scene, const SceneEdit& edit);

/// `scene` with `edit` applied, not checked: checkSceneEdit before, checkScene after.
Scene withSceneEdit(const Scene& scene, const SceneEdit& edit);

/// True when both edits set the same setting (successive values of one spin box, which merge).
bool sameSetting(const SceneEdit& a, const SceneEdit& b);

/// True for the edits that change the posture path (only the interpolation); the others
/// change arm, timing, controller or simulation.
bool editsPath(const SceneEdit& edit);

}  // namespace posturelab
