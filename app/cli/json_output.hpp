// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// JSON building blocks of posturelab-cli's kinematics output (nlohmann-json, shortest
/// round-trip representation of every double: no precision is lost).

#include <iosfwd>
#include <variant>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "posturelab/core/result.hpp"

namespace posturelab::cli {

/// [x, y] of a point [m].
nlohmann::json pointJson(const Eigen::Vector2d& point);
/// [v_0, …, v_{n−1}] of a vector.
nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& values);
/// [[x, y], …] of the columns of a 2×m matrix of points [m].
nlohmann::json pointsJson(const Eigen::Ref<const Eigen::Matrix2Xd>& points);
/// Writes `document` on one line followed by a newline.
void printJson(std::ostream& out, const nlohmann::json& document);
/// Ok when every number in `document` is finite (nlohmann would print NaN and ±∞ as null);
/// otherwise names the first non-finite value by its JSON pointer, e.g. "/tip/0 is inf".
Result<std::monostate> checkFiniteJson(const nlohmann::json& document);

}  // namespace posturelab::cli
