// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/model/simulation_settings.hpp"

#include <array>
#include <utility>

namespace posturelab {
namespace {

template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<ControllerType, 4> kControllerNames{{
    {ControllerType::Feedforward, "feedforward"},
    {ControllerType::Pd, "pd"},
    {ControllerType::OpenLoop, "open-loop"},
    {ControllerType::ComputedTorque, "computed-torque"},
}};
constexpr NameTable<IntegratorType, 3> kIntegratorNames{{
    {IntegratorType::Euler, "euler"},
    {IntegratorType::SemiImplicitEuler, "semi-implicit-euler"},
    {IntegratorType::Rk4, "rk4"},
}};
constexpr NameTable<PlantType, 2> kPlantNames{{
    {PlantType::Rigid, "rigid"},
    {PlantType::Box2d, "box2d"},
}};
constexpr NameTable<TimingProfile, 4> kProfileNames{{
    {TimingProfile::BangBang, "bang-bang"},
    {TimingProfile::Trapezoidal, "trapezoidal"},
    {TimingProfile::Quintic, "quintic"},
    {TimingProfile::TimeOptimal, "time-optimal"},
}};
constexpr NameTable<PathInterpolation, 2> kInterpolationNames{{
    {PathInterpolation::CubicSpline, "cubic-spline"},
    {PathInterpolation::Linear, "linear"},
}};

constexpr NameTable<ControllerType, 4> kControllerDisplayNames{{
    {ControllerType::Feedforward, "Feedforward"},
    {ControllerType::Pd, "PD"},
    {ControllerType::OpenLoop, "Open loop"},
    {ControllerType::ComputedTorque, "Computed torque"},
}};
constexpr NameTable<PlantType, 2> kPlantDisplayNames{{
    {PlantType::Rigid, "Rigid body"},
    {PlantType::Box2d, "Box2D"},
}};
constexpr NameTable<IntegratorType, 3> kIntegratorDisplayNames{{
    {IntegratorType::Euler, "Explicit Euler"},
    {IntegratorType::SemiImplicitEuler, "Semi-implicit Euler"},
    {IntegratorType::Rk4, "Runge–Kutta 4"},
}};
constexpr NameTable<TimingProfile, 4> kProfileDisplayNames{{
    {TimingProfile::BangBang, "Bang-bang"},
    {TimingProfile::Trapezoidal, "Trapezoidal"},
    {TimingProfile::Quintic, "Quintic"},
    {TimingProfile::TimeOptimal, "Time-optimal"},
}};
constexpr NameTable<PathInterpolation, 2> kInterpolationDisplayNames{{
    {PathInterpolation::CubicSpline, "Cubic spline"},
    {PathInterpolation::Linear, "Linear"},
}};

template <class Enum, std::size_t N>
std::string_view nameOf(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [key, name] : table)
    if (key == value) return name;
  return "unknown";
}

template <class Enum, std::size_t N>
std::optional<Enum> valueOf(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [key, text] : table)
    if (text == name) return key;
  return std::nullopt;
}

}  // namespace

std::string_view toString(ControllerType value) { return nameOf(kControllerNames, value); }
std::string_view toString(IntegratorType value) { return nameOf(kIntegratorNames, value); }
std::string_view toString(PlantType value) { return nameOf(kPlantNames, value); }
std::string_view toString(TimingProfile value) { return nameOf(kProfileNames, value); }
std::string_view toString(PathInterpolation value) { return nameOf(kInterpolationNames, value); }

std::string_view displayName(ControllerType value) { return nameOf(kControllerDisplayNames, value); }
std::string_view displayName(PlantType value) { return nameOf(kPlantDisplayNames, value); }
std::string_view displayName(IntegratorType value) { return nameOf(kIntegratorDisplayNames, value); }
std::string_view displayName(TimingProfile value) { return nameOf(kProfileDisplayNames, value); }
std::string_view displayName(PathInterpolation value) { return nameOf(kInterpolationDisplayNames, value); }

std::optional<ControllerType> controllerTypeFromString(std::string_view name) {
  return valueOf(kControllerNames, name);
}
std::optional<IntegratorType> integratorTypeFromString(std::string_view name) {
  return valueOf(kIntegratorNames, name);
}
std::optional<PlantType> plantTypeFromString(std::string_view name) {
  return valueOf(kPlantNames, name);
}
std::optional<TimingProfile> timingProfileFromString(std::string_view name) {
  return valueOf(kProfileNames, name);
}
std::optional<PathInterpolation> pathInterpolationFromString(std::string_view name) {
  return valueOf(kInterpolationNames, name);
}

std::vector<ControllerType> comparedControllers(ControllerType own) {
  std::vector<ControllerType> others;
  for (ControllerType type : kAllControllers)
    if (type != own) others.push_back(type);
  return others;
}

}  // namespace posturelab
