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
/// Every joint's torque limit [N·m]; 0 removes the limit (ideal motors).
struct SetTorqueLimit { double newtonMetres = 0.0; };
/// Every joint's speed limit [rad/s]; 0 removes the limit.
struct SetSpeedLimit { double radiansPerSecond = 0.0; };
/// One joint's torque limit [N·m] > 0 (`joint` 0-based, in [0, n)); the others keep theirs: a
/// number becomes an array of n with entry `joint` changed. Refused when the arm has no torque
/// limit yet (set one for every joint first).
struct SetJointTorqueLimit { int joint = 0; double newtonMetres = 0.0; };
/// One joint's speed limit [rad/s] > 0, as SetJointTorqueLimit.
struct SetJointSpeedLimit { int joint = 0; double radiansPerSecond = 0.0; };
/// The time-optimal profile's share f of the torque limit, in (0, 1].
struct SetTorqueFraction { double fraction = 1.0; };
}  // namespace edit

using SceneEdit =
    std::variant<edit::SetControllerType, edit::SetGain, edit::SetTimingProfile, edit::SetDuration,
                 edit::SetInterpolation, edit::SetTimeStep, edit::SetIntegrator, edit::SetPlant,
                 edit::SetLinkCount, edit::SetLinkLength, edit::SetLinkMass, edit::SetGravity,
                 edit::SetTorqueLimit, edit::SetSpeedLimit, edit::SetJointTorqueLimit,
                 edit::SetJointSpeedLimit, edit::SetTorqueFraction>;

/// Why `edit` cannot be applied to `scene` at all: a link count out of [1, kMaxSceneLinks]
/// (checked before anything is sized) or no link to copy, a joint's limit for a joint outside
/// [0, n) or for an arm without that limit; nullopt when it can.
std::optional<SceneFault> checkSceneEdit(const Scene& scene, const SceneEdit& edit);

/// `scene` with `edit` applied, not checked: checkSceneEdit before, checkScene after.
Scene withSceneEdit(const Scene& scene, const SceneEdit& edit);

/// True when both edits set the same setting (successive values of one spin box, which merge):
/// the same gain, the same joint's limit.
bool sameSetting(const SceneEdit& a, const SceneEdit& b);

/// True for the edits that change the posture path (only the interpolation); the others
/// change arm, timing, controller or simulation.
bool editsPath(const SceneEdit& edit);

}  // namespace posturelab
