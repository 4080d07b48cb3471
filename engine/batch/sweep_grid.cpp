// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/batch/sweep_grid.hpp"

#include <charconv>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json.hpp"

namespace posturelab {
namespace {

using Json = nlohmann::ordered_json;

/// FNV-1a, 64 bits: h ← (h ⊕ byte)·1099511628211 from h₀ = 14695981039346656037.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::optional<long long> wholeInteger(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || ptr != end) return std::nullopt;
  return value;
}

/// The base scene written out with every optional key present that a sweep may vary
/// (plant_model, arm.width), to check that a pointer names a key the reader knows.
Json pointerCheckDocument(const SceneFile& base) {
  SceneFile full = base;
  full.form.plantModelGiven = true;
  if (!full.scene.arm.width) full.scene.arm.width = full.scene.arm.effectiveWidth();
  return Json::parse(sceneToJson(full));
}

}  // namespace

Result<SweepShard> parseSweepShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto k = slash == std::string::npos ? std::nullopt : wholeInteger(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : wholeInteger(text.substr(slash + 1));
  if (!k || !n) return fail("'" + text + "': expected K/N, e.g. 3/8");
  if (*n < 1 || *n > kMaxSweepRuns) return fail("'" + text + "': N must be in 1 … " + std::to_string(kMaxSweepRuns));
  if (*k < 1 || *k > *n) return fail("'" + text + "': K must be in 1 … N");
  return SweepShard{static_cast<int>(*k), static_cast<int>(*n)};
}

Result<SweepGrid> SweepGrid::create(SweepDefinition definition) {
  if (definition.controllers.empty()) return fail("a sweep needs at least one controller");
  if (auto valid = validateSceneFile(definition.base); !valid) return valid.failure();
  SweepGrid grid;
  grid.baseJson_ = sceneToJson(definition.base);
  grid.baseDocument_ = std::make_shared<const Json>(Json::parse(grid.baseJson_));
  const Json check = pointerCheckDocument(definition.base);
  long long points = 1;
  for (std::size_t a = 0; a < definition.axes.size(); ++a) {
    const SweepAxis& axis = definition.axes[a];
    for (std::size_t b = 0; b < a; ++b)
      if (definition.axes[b].pointer == axis.pointer) return fail(axis.pointer + ": varied twice");
    if (axis.values.empty()) return fail(axis.pointer + ": no values");
    const Json::json_pointer pointer(axis.pointer);
    if (!check.contains(pointer))
      return fail(axis.pointer + ": not a key of the scene (pointers name keys of the scene file, "
                                 "e.g. /controller/kp, /arm/links, /obstacles/0/radius)");
    points *= static_cast<long long>(axis.values.size());
    if (points * static_cast<long long>(definition.controllers.size()) > kMaxSweepRuns)
      return fail("the grid has more than " + std::to_string(kMaxSweepRuns) + " runs");
  }
  grid.points_ = points;

  std::string canonical = grid.baseJson_;
  for (const SweepAxis& axis : definition.axes) {
    canonical += "\naxis " + axis.pointer;
    for (const SweepValue& value : axis.values) canonical += " " + value.json;
  }
  canonical += "\ncontrollers";
  for (ControllerType c : definition.controllers) canonical += " " + std::string(toString(c));
  canonical += "\nplant " + (definition.plant ? std::string(toString(*definition.plant)) : std::string("scene"));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(canonical)));
  grid.fingerprint_ = hex;
  grid.definition_ = std::move(definition);

  for (long long p = 0; p < grid.points_; ++p) {
    auto scene = grid.sceneAt(p);
    if (!scene) return scene.failure();
  }
  return grid;
}

std::vector<int> SweepGrid::valueIndices(long long point) const {
  const auto& axes = definition_.axes;
  std::vector<int> indices(axes.size(), 0);
  for (std::size_t a = axes.size(); a-- > 0;) {
    const auto size = static_cast<long long>(axes[a].values.size());
    indices[a] = static_cast<int>(point % size);
    point /= size;
  }
  return indices;
}

std::vector<std::string> SweepGrid::valueLabels(long long point) const {
  const std::vector<int> indices = valueIndices(point);
  std::vector<std::string> labels;
  for (std::size_t a = 0; a < indices.size(); ++a)
    labels.push_back(definition_.axes[a].values[static_cast<std::size_t>(indices[a])].label);
  return labels;
}

Result<Scene> SweepGrid::sceneAt(long long point) const {
  Json document = *baseDocument_;
  const std::vector<int> indices = valueIndices(point);
  std::string where;
  for (std::size_t a = 0; a < indices.size(); ++a) {
    const SweepAxis& axis = definition_.axes[a];
    const SweepValue& value = axis.values[static_cast<std::size_t>(indices[a])];
    document[Json::json_pointer(axis.pointer)] = Json::parse(value.json);
    where += (where.empty() ? "" : ", ") + axis.pointer + " = " + value.label;
  }
  auto scene = parseSceneDocument(document);
  if (!scene) return fail("grid point " + std::to_string(point) + " (" + where + "): " + scene.error());
  if (auto model = scene->armModel(); !model)
    return fail("grid point " + std::to_string(point) + " (" + where + "): " + model.error());
  if (auto model = scene->plantArmModel(); !model)
    return fail("grid point " + std::to_string(point) + " (" + where + "): " + model.error());
  if (auto gains = scene->controllerSettings(); !gains)
    return fail("grid point " + std::to_string(point) + " (" + where + "): " + gains.error());
  return scene;
}

std::vector<long long> SweepGrid::shardRuns(const SweepShard& shard) const {
  std::vector<long long> runs;
  for (long long r = shard.index - 1; r < this->runs(); r += shard.count) runs.push_back(r);
  return runs;
}

}  // namespace posturelab
