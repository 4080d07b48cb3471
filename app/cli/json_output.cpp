// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/json_output.hpp"

#include <cmath>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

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

Result<std::monostate> checkFiniteJson(const nlohmann::json& document) {
  // Depth-first without recursion: (value, its pointer).
  std::vector<std::pair<const nlohmann::json*, std::string>> pending{{&document, ""}};
  while (!pending.empty()) {
    const auto [value, pointer] = pending.back();
    pending.pop_back();
    if (value->is_number_float()) {
      const double x = value->get<double>();
      if (!std::isfinite(x)) return fail((pointer.empty() ? "/" : pointer) + " is " + (std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf"));
    } else if (value->is_array()) {
      for (std::size_t k = value->size(); k-- > 0;) pending.emplace_back(&(*value)[k], pointer + "/" + std::to_string(k));
    } else if (value->is_object()) {
      for (auto it = value->begin(); it != value->end(); ++it) pending.emplace_back(&it.value(), pointer + "/" + it.key());
    }
  }
  return std::monostate{};
}

}  // namespace posturelab::cli
