// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The choices a scene makes about how it is run: controller, gains, time scaling,
/// integrator, plant. Names are the scene file's and the CLI's (docs/design.md section 4).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace posturelab {

/// Which control law produces the joint torques.
enum class ControllerType {
  Feedforward,     ///< τ = τ_ff + Kv(q̇_d − q̇) + Kp(q_d − q), paper (15)
  Pd,              ///< τ = Kv(q̇_d − q̇) + Kp(q_d − q)
  OpenLoop,        ///< τ = τ_ff
  ComputedTorque,  ///< τ = M(q)(q̈_d + Kv ė + Kp e) + c + g
};

/// How the plant state is advanced over one step with the torque held.
enum class IntegratorType {
  Euler,              ///< explicit Euler, the paper's
  SemiImplicitEuler,  ///< velocity first, then position with the new velocity
  Rk4,                ///< classic fourth-order Runge–Kutta
};

/// What is being controlled.
enum class PlantType {
  Rigid,  ///< the exact rigid-body dynamics (RNEA/ABA)
  Box2d,  ///< Box2D bodies and revolute joints, with real contacts
};

/// The time scaling z(t), z: 0 → 1 over the duration.
enum class TimingProfile {
  BangBang,     ///< z̈ = +4/T² then −4/T², the paper's
  Trapezoidal,  ///< accelerate, cruise, decelerate
  Quintic,      ///< z = 10τ³ − 15τ⁴ + 6τ⁵, τ = t/T: zero velocity and acceleration at both ends
  /// The fastest z(t) from rest to rest within the motors' limits (arm.torque_limit,
  /// arm.speed_limit): T is the result (engine/control/time_optimal_scaling.hpp)
  TimeOptimal,
};

/// How the posture path η(z) passes through its waypoints.
enum class PathInterpolation {
  CubicSpline,  ///< C² natural cubic spline, exact η′ and η″
  Linear,       ///< piecewise linear: η″ has impulses at the corners, so τ_ff jumps there
};

/// Every controller, in the order the workbench lists and runs them (feedforward, PD, open
/// loop, computed torque).
inline constexpr std::array<ControllerType, 4> kAllControllers = {
    ControllerType::Feedforward, ControllerType::Pd, ControllerType::OpenLoop,
    ControllerType::ComputedTorque};
/// Every controller in the paper's Fig. 7 order (open loop, PD, feedforward), then computed
/// torque: the rows of `posturelab-cli run --controller all`.
inline constexpr std::array<ControllerType, 4> kPaperFigureControllers = {
    ControllerType::OpenLoop, ControllerType::Pd, ControllerType::Feedforward,
    ControllerType::ComputedTorque};
/// Every plant.
inline constexpr std::array<PlantType, 2> kAllPlants = {PlantType::Rigid, PlantType::Box2d};

/// The scene file's names: "feedforward", "pd", "open-loop", "computed-torque", …
std::string_view toString(ControllerType value);
std::string_view toString(IntegratorType value);
std::string_view toString(PlantType value);
std::string_view toString(TimingProfile value);
std::string_view toString(PathInterpolation value);
std::optional<ControllerType> controllerTypeFromString(std::string_view name);
std::optional<IntegratorType> integratorTypeFromString(std::string_view name);
std::optional<PlantType> plantTypeFromString(std::string_view name);
std::optional<TimingProfile> timingProfileFromString(std::string_view name);
std::optional<PathInterpolation> pathInterpolationFromString(std::string_view name);

/// What a person reads: "Feedforward", "PD", "Open loop", "Computed torque" (legends,
/// status bar, menus; the same words everywhere).
std::string_view displayName(ControllerType value);
/// "Rigid body", "Box2D".
std::string_view displayName(PlantType value);
/// "Explicit Euler", "Semi-implicit Euler", "Runge–Kutta 4".
std::string_view displayName(IntegratorType value);
/// "Bang-bang", "Trapezoidal", "Quintic", "Time-optimal".
std::string_view displayName(TimingProfile value);
/// "Cubic spline", "Linear".
std::string_view displayName(PathInterpolation value);

/// The controllers compared with the scene's own, in the order the workbench runs and lists
/// them (feedforward, PD, open loop, computed torque), without `own`.
std::vector<ControllerType> comparedControllers(ControllerType own);

/// Controller choice and gains. Gains are per joint (size n) once resolved for an arm.
struct ControllerSettings {
  ControllerType type = ControllerType::Feedforward;
  Eigen::VectorXd kp;  ///< position gains [N·m/rad], size n (paper: 4.0 each)
  Eigen::VectorXd kv;  ///< velocity gains [N·m·s/rad], size n (paper: 0.02 each)
};

}  // namespace posturelab
