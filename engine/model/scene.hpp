// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene: everything a user sets up for one experiment (arm, posture path, timing,
/// controller, simulation, obstacles), physics and settings only. What is a valid scene:
/// engine/model/scene_check.hpp. The scene knows no file: how a file wrote it and the keys it
/// does not know live in the file layer (engine/io/scene_file.hpp); reading and writing:
/// engine/io/scene_json.hpp.

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "posturelab/model/arm_model.hpp"
#include "posturelab/model/obstacle.hpp"
#include "posturelab/model/scene_check.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// A gain (or a per-joint limit): one number for every joint, or one number per joint.
using GainValue = std::variant<double, std::vector<double>>;

/// The arm: dynamics (ArmDefinition) and where and how wide it is drawn.
struct SceneArm {
  /// Links base to tip and gravity; `inertia` nullopt means "uniform-beam" (m·L²/12).
  ArmDefinition definition;
  Eigen::Vector2d base = Eigen::Vector2d::Zero();  ///< position of joint 1 in the world [m]
  std::optional<double> width;  ///< drawn / collision width of every link [m] > 0; default L_1/4
  /// The largest |τ_i| each joint's motor gives [N·m] > 0: one number for every joint or one
  /// per joint; nullopt: ideal motors (no saturation, no `saturated` trace column).
  std::optional<GainValue> torqueLimit;
  /// The largest |q̇_i| [rad/s] > 0, one number or one per joint; used by the time-optimal timing.
  std::optional<GainValue> speedLimit;

  /// The width used for drawing and contacts [m]: `width`, or a quarter of link 1's length.
  double effectiveWidth() const;
  bool operator==(const SceneArm&) const = default;
};

/// The posture path: waypoints in posture space and how they are joined.
struct ScenePath {
  std::vector<Posture> waypoints;  ///< ≥ 2, consecutive ones distinct [rad]
  PathInterpolation interpolation = PathInterpolation::CubicSpline;
  bool operator==(const ScenePath&) const = default;
};

/// The time scaling z(t) of the path.
struct SceneTiming {
  TimingProfile profile = TimingProfile::BangBang;
  double duration = 8.0;  ///< T [s] > 0 (paper: 8)
  /// Trapezoidal profile only: fraction of T spent accelerating (and as much decelerating),
  /// in (0, 0.5], default 0.25.
  double accelFraction = 0.25;
  /// Time-optimal profile only: the share f ∈ (0, 1] of arm.torque_limit the feedforward torque
  /// may use (the rest is left for feedback); `duration` is then the computed T.
  double torqueFraction = 1.0;
  bool operator==(const SceneTiming&) const = default;
};

/// The controller and its gains as given.
struct SceneController {
  ControllerType type = ControllerType::Feedforward;
  GainValue kp = 4.0;   ///< [N·m/rad] (paper: 4.0); for computed torque, [1/s²] of ë + Kv ė + Kp e = 0
  GainValue kv = 0.02;  ///< [N·m·s/rad] (paper: 0.02); for computed torque, [1/s]
  bool operator==(const SceneController&) const = default;
};

/// Stepping and plant.
struct SceneSimulation {
  double dt = 0.005;  ///< control step [s] (paper: 5 ms), 0 < dt ≤ duration
  IntegratorType integrator = IntegratorType::Euler;
  PlantType plant = PlantType::Rigid;
  int substeps = 1;   ///< plant steps per control step, torque held, in [1, 10000]
  bool operator==(const SceneSimulation&) const = default;
};

/// How the plant differs from the controller's model: every link's mass and inertia scaled by
/// `massScale`, and a point mass `tipPayload` at the tip.
struct ScenePlantModel {
  double massScale = 1.0;   ///< plant mass / model mass, per link, > 0
  double tipPayload = 0.0;  ///< point mass at the tip of link n [kg] ≥ 0
  bool operator==(const ScenePlantModel&) const = default;
};

/// One whole scene.
struct Scene {
  std::string name;  ///< shown in the title bar and summaries; may be empty
  SceneArm arm;
  ScenePath path;
  SceneTiming timing;
  SceneController controller;
  SceneSimulation simulation;
  ScenePlantModel plantModel;
  std::vector<Obstacle> obstacles;

  /// The paper's scene (docs/design.md section 1) with the example path and obstacles of
  /// scenes/paper.json: n = 10, L = 0.08 m, m = 0.3 kg, T = 8 s bang-bang, Euler at 5 ms,
  /// Kp = 4, Kv = 0.02, feedforward, rigid plant.
  static Scene paperDefaults();

  int links() const { return static_cast<int>(arm.definition.links.size()); }
  /// L_i [m], size n: what PostureJacobian(linkLengths) needs.
  Eigen::VectorXd linkLengths() const;
  /// The controller's model of the arm (validated).
  Result<ArmModel> armModel() const;
  /// The arm that is simulated: the model with `plantModel` applied (mass scale; tip payload
  /// added to link n with its centre of mass and inertia moved by the parallel-axis rule).
  Result<ArmModel> plantArmModel() const;
  /// arm.torque_limit resolved to n joints [N·m]; nullopt when the scene has none.
  Result<std::optional<Eigen::VectorXd>> torqueLimits() const;
  /// arm.speed_limit resolved to n joints [rad/s]; nullopt when the scene has none.
  Result<std::optional<Eigen::VectorXd>> speedLimits() const;
  /// Controller type and gains resolved to size-n vectors; fails if an array has the wrong length.
  Result<ControllerSettings> controllerSettings() const;

  /// Same scene: every value equal, doubles compared exactly, obstacles' ids included.
  bool operator==(const Scene&) const = default;
};

/// Resolves a gain to n joints: a number is repeated, an array must have exactly n entries.
/// @param gain a number or an array; @param n the number of joints;
/// @param what names the gain in the message, e.g. "kp".
Result<Eigen::VectorXd> resolveGain(const GainValue& gain, int n, const std::string& what);

}  // namespace posturelab
