// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The scene: everything a user sets up for one experiment (arm, posture path, timing,
/// controller, simulation, obstacles), as the scene file (docs/design.md section 4, version 1)
/// describes it. The scene also remembers how the file gave links (a count or per link) and
/// gains (one number or per joint). Keys of the file it does not know live with the file
/// format, not here: engine/io/scene_file.hpp; reading and writing: engine/io/scene_json.hpp.

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "engine/model/arm_model.hpp"
#include "engine/model/obstacle.hpp"
#include "engine/core/posture.hpp"
#include "engine/core/result.hpp"
#include "engine/model/simulation_settings.hpp"

namespace posturelab {

/// How `arm.links` was written: a count with `link_length`/`link_mass`/`inertia`, or an
/// array of per-link objects `{ "length", "mass", "inertia", "com_offset", "friction" }`.
enum class LinksForm {
  Uniform,  ///< "links": n, "link_length": L, "link_mass": m — all links equal
  PerLink,  ///< "links": [ {…}, … ]
};

/// The arm: dynamics (ArmDefinition) and where and how wide it is drawn.
struct SceneArm {
  /// Links base to tip and gravity; `inertia` nullopt means "uniform-beam" (m·L²/12).
  ArmDefinition definition;
  Eigen::Vector2d base = Eigen::Vector2d::Zero();  ///< position of joint 1 in the world [m]
  std::optional<double> width;  ///< drawn / collision width of every link [m] > 0; default L_1/4
  /// How `links` is written back. Uniform is written per link anyway if the links differ.
  LinksForm linksForm = LinksForm::Uniform;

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
  /// in (0, 0.5]; file key "accel_fraction", default 0.25.
  double accelFraction = 0.25;
  bool operator==(const SceneTiming&) const = default;
};

/// A gain as the file gives it: one number for every joint, or one number per joint.
using GainValue = std::variant<double, std::vector<double>>;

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

/// How the plant differs from the controller's model (file key "plant_model", optional):
/// every link's mass and inertia scaled by `massScale`, and a point mass `tipPayload` at the tip.
struct ScenePlantModel {
  double massScale = 1.0;   ///< plant mass / model mass, per link, > 0
  double tipPayload = 0.0;  ///< point mass at the tip of link n [kg] ≥ 0
  bool present = false;     ///< the file had "plant_model" (written back only then or if non-default)
  bool operator==(const ScenePlantModel&) const = default;
};

/// One whole scene (scene file version 1).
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
  /// Controller type and gains resolved to size-n vectors; fails if an array has the wrong length.
  Result<ControllerSettings> controllerSettings() const;

  /// Same scene: every value equal, doubles compared exactly, obstacles' ids included.
  bool operator==(const Scene&) const = default;
};

/// Resolves a gain to n joints: a number is repeated, an array must have exactly n entries.
/// @param pointer the JSON pointer named in the message, e.g. "/controller/kp".
Result<Eigen::VectorXd> resolveGain(const GainValue& gain, int n, const std::string& pointer);

/// Checks every value of a scene that is already typed (ranges, counts, array lengths,
/// degenerate obstacles, consecutive duplicate waypoints). The message names the key as a
/// JSON pointer of the scene file and the reason, e.g. "/obstacles/1/radius: must be > 0 (got -0.1)".
/// parseScene runs it before returning; the GUI runs it on edited scenes.
Result<std::monostate> validateScene(const Scene& scene);

/// Maximum number of links a scene may have.
inline constexpr int kMaxSceneLinks = 100000;
/// Maximum number of control steps (duration / dt) a scene may ask for.
inline constexpr double kMaxSceneSteps = 1e7;
/// Maximum plant substeps per control step.
inline constexpr int kMaxSubsteps = 10000;
/// Maximum number of obstacles a scene may have.
inline constexpr int kMaxSceneObstacles = 10000;
/// Maximum vertices of one polygon obstacle.
inline constexpr int kMaxPolygonPoints = 1000;
/// Consecutive waypoints closer than this in posture space [rad] are refused as duplicates.
inline constexpr double kMinWaypointSpacing = 1e-9;
/// Polygons with less area than this [m²] are refused as degenerate.
inline constexpr double kMinPolygonArea = 1e-12;

/// Physical bounds of a scene (docs/scene-files.md, "Limits"): beyond them the arithmetic, not the model,
/// decides the answer (angles of 1e300 rad have no digits left for sin/cos; lengths of 1e-200 m
/// square to zero). validateScene refuses values outside them; the CLI's ik, fk and plan
/// options use the same bounds.
/// Shortest length of anything [m]: link lengths, widths, radii, box sides.
inline constexpr double kMinSceneLength = 1e-6;
/// Largest length or coordinate [m]: links, the whole arm, widths, obstacle sizes, |x|, |y|.
inline constexpr double kMaxSceneExtent = 1e4;
/// Largest |a1|, |a2|, |α0| of a posture and |angle| of a box [rad] (≈ 160 turns).
inline constexpr double kMaxPostureMagnitude = 1e3;
/// Link masses and the tip payload [kg] lie in [kMinLinkMass, kMaxSceneMass] (payload from 0).
inline constexpr double kMinLinkMass = 1e-6;
inline constexpr double kMaxSceneMass = 1e6;
/// Explicit link inertias [kg·m²] lie in [kMinLinkInertia, kMaxLinkInertia].
inline constexpr double kMinLinkInertia = 1e-20;
inline constexpr double kMaxLinkInertia = 1e14;
/// Largest gravity [m/s²], friction [N·m·s/rad] and gain (kp [N·m/rad], kv [N·m·s/rad]).
inline constexpr double kMaxGravity = 1e3;
inline constexpr double kMaxFriction = 1e6;
inline constexpr double kMaxGain = 1e9;
/// plant_model.mass_scale lies in [1/kMaxMassScale, kMaxMassScale].
inline constexpr double kMaxMassScale = 1e3;
/// Longest duration [s].
inline constexpr double kMaxSceneDuration = 1e6;

/// Checks one posture against kMaxPostureMagnitude (finite, |a1|, |a2|, |α0| ≤ bound);
/// the message names `what` and the component, e.g. "--goal-posture: a1 must be …".
Result<std::monostate> checkPostureMagnitude(const Posture& lambda, const std::string& what);
/// Checks a length against [kMinSceneLength, kMaxSceneExtent]; the message names `what`.
Result<std::monostate> checkSceneLength(double length, const std::string& what);
/// Checks a coordinate against |x| ≤ kMaxSceneExtent; the message names `what`.
Result<std::monostate> checkSceneCoordinate(double x, const std::string& what);

}  // namespace posturelab
