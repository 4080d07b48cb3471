// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_json_print.hpp"

#include <cstddef>

namespace posturelab {

void printSceneJson(const nlohmann::ordered_json& value, std::string& out, int indent) {
  using Json = nlohmann::ordered_json;
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string close(static_cast<std::size_t>(indent), ' ');
  if (value.is_object()) {
    if (value.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      if (!first) out += ",\n";
      first = false;
      out += pad + Json(key).dump() + ": ";
      printSceneJson(item, out, indent + 2);
    }
    out += "\n" + close + "}";
    return;
  }
  if (value.is_array()) {
    bool flat = true;
    for (const auto& item : value) flat = flat && !item.is_structured();
    if (flat) {
      out += "[";
      for (std::size_t k = 0; k < value.size(); ++k) out += (k ? ", " : "") + value[k].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < value.size(); ++k) {
      out += pad;
      printSceneJson(value[k], out, indent + 2);
      out += k + 1 < value.size() ? ",\n" : "\n";
    }
    out += close + "]";
    return;
  }
  out += value.dump();
}

}  // namespace posturelab
