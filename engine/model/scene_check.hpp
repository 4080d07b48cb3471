// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What a valid scene is: the bounds of every quantity (README "Limits") and the check that
/// finds the first value outside them, reported as a typed place in the model (ModelPath,
/// engine/model/model_path.hpp) and a reason. The check knows no file: the scene file layer
/// names the place as a JSON pointer (engine/io/scene_validation.hpp).

#include <optional>
#include <string>
#include <variant>

#include "posturelab/core/posture.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/model/model_path.hpp"

namespace posturelab {

struct Scene;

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

/// Physical bounds of a scene (README "Limits"): beyond them the arithmetic, not the model,
/// decides the answer (angles of 1e300 rad have no digits left for sin/cos; lengths of 1e-200 m
/// square to zero). checkScene refuses values outside them; the CLI's ik, fk and plan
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
/// Largest motor limit: arm.torque_limit [N·m] and arm.speed_limit [rad/s].
inline constexpr double kMaxMotorLimit = 1e9;
/// plant_model.mass_scale lies in [1/kMaxMassScale, kMaxMassScale].
inline constexpr double kMaxMassScale = 1e3;
/// Longest duration [s].
inline constexpr double kMaxSceneDuration = 1e6;

/// The first value of `scene` that is out of bounds (ranges, counts, array lengths, degenerate
/// obstacles, consecutive duplicate waypoints, an arm that does not build), in the order arm,
/// path, timing, controller, simulation, plant, obstacles; nullopt for a valid scene.
std::optional<SceneFault> checkScene(const Scene& scene);

/// checkScene as a Result for the engine's layers that hold no file (simulation, stability,
/// planning): the message names the place in the model's words (describePath), e.g.
/// "link 4 mass: must be between 1e-06 and 1000000 kg (got 0)". Scenes read from a file or
/// edited in the workbench were checked with the file's words before (validateSceneFile).
Result<std::monostate> validateScene(const Scene& scene);

/// Checks one posture against kMaxPostureMagnitude (finite, |a1|, |a2|, |α0| ≤ bound);
/// the message names `what` and the component, e.g. "--goal-posture: a1 must be …".
Result<std::monostate> checkPostureMagnitude(const Posture& lambda, const std::string& what);
/// Checks a length against [kMinSceneLength, kMaxSceneExtent]; the message names `what`.
Result<std::monostate> checkSceneLength(double length, const std::string& what);
/// Checks a coordinate against |x| ≤ kMaxSceneExtent; the message names `what`.
Result<std::monostate> checkSceneCoordinate(double x, const std::string& what);

}  // namespace posturelab
