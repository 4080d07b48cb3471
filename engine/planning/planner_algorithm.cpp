// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// The planners' names (posture_planner.hpp), apart from the planner: a program that only
/// names them (posturelab-cli's `plan --help`) does not link OMPL.

#include <array>
#include <utility>

#include "posturelab/planning/posture_planner.hpp"

namespace posturelab {
namespace {

constexpr std::array<std::pair<PlannerAlgorithm, std::string_view>, 5> kPlannerNames{{
    {PlannerAlgorithm::RrtConnect, "rrt-connect"},
    {PlannerAlgorithm::Rrt, "rrt"},
    {PlannerAlgorithm::RrtStar, "rrt-star"},
    {PlannerAlgorithm::Prm, "prm"},
    {PlannerAlgorithm::Kpiece, "kpiece"},
}};

}  // namespace

std::string_view toString(PlannerAlgorithm algorithm) {
  for (const auto& [key, name] : kPlannerNames)
    if (key == algorithm) return name;
  return "unknown";
}

std::optional<PlannerAlgorithm> plannerAlgorithmFromString(std::string_view name) {
  for (const auto& [key, text] : kPlannerNames)
    if (text == name) return key;
  return std::nullopt;
}

}  // namespace posturelab
