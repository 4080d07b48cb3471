// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/json_output.hpp"

#include <ostream>

namespace posturelab::cli {

nlohmann::json pointJson(const Eigen::Vector2d& point) {
  return nlohmann::json::array({point.x(), point.y()});
}

nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& values) {
  nlohmann::json array = nlohmann::json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) array.push_back(values[i]);
  return array;
}

nlohmann::json pointsJson(const Eigen::Ref<const Eigen::Matrix2Xd>& points) {
  nlohmann::json array = nlohmann::json::array();
  for (Eigen::Index i = 0; i < points.cols(); ++i) array.push_back(pointJson(points.col(i)));
  return array;
}

void printJson(std::ostream& out, const nlohmann::json& document) { out << document.dump() << "\n"; }

}  // namespace posturelab::cli
