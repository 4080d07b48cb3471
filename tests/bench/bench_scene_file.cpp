// SPDX-License-Identifier: GPL-3.0-or-later
// Reading and writing scene files: the paper scene, an arm of 100 000 per-link objects, and
// 100 000 members of one unknown object (kept and written back), each parsed and validated,
// and each written back as text.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "posturelab/io/scene_json.hpp"

namespace {

using namespace posturelab;

std::string paperText() {
  std::ifstream file(std::string(POSTURELAB_SCENES_DIR) + "/paper.json", std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The paper scene with `member` ("\"key\": value") added at the top level.
std::string withMember(const std::string& member) {
  std::string text = paperText();
  return text.insert(text.find('{') + 1, member + ",");
}

/// 100 000 links, each its own object (the largest arm a scene may have).
std::string manyLinksText() {
  auto document = nlohmann::ordered_json::parse(paperText());
  auto& arm = document["arm"];
  for (const char* key : {"link_length", "link_mass", "inertia"}) arm.erase(key);
  arm["links"] = nlohmann::ordered_json::array();
  for (int i = 0; i < kMaxSceneLinks; ++i) arm["links"].push_back({{"length", 1e-3}, {"mass", 0.3}});
  return document.dump();
}

/// 100 000 members of one object under an unknown key.
std::string wideUnknownText() {
  std::string members = "{";
  for (int k = 0; k < 100000; ++k) members += (k ? ",\"k" : "\"k") + std::to_string(k) + "\":" + std::to_string(k);
  return withMember("\"x_members\": " + members + "}");
}

void parse(benchmark::State& state, const std::string& text) {
  if (!parseSceneFile(text)) {
    state.SkipWithError(parseSceneFile(text).error().c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(parseSceneFile(text));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}

void write(benchmark::State& state, const std::string& text) {
  const auto file = parseSceneFile(text);
  if (!file) {
    state.SkipWithError(file.error().c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(sceneToJson(*file));
}

void BM_SceneParsePaper(benchmark::State& state) { parse(state, paperText()); }
BENCHMARK(BM_SceneParsePaper);

void BM_SceneParse100kLinks(benchmark::State& state) { parse(state, manyLinksText()); }
BENCHMARK(BM_SceneParse100kLinks)->Unit(benchmark::kMillisecond);

void BM_SceneParse100kUnknownMembers(benchmark::State& state) { parse(state, wideUnknownText()); }
BENCHMARK(BM_SceneParse100kUnknownMembers)->Unit(benchmark::kMillisecond);

void BM_SceneWritePaper(benchmark::State& state) { write(state, paperText()); }
BENCHMARK(BM_SceneWritePaper);

void BM_SceneWrite100kLinks(benchmark::State& state) { write(state, manyLinksText()); }
BENCHMARK(BM_SceneWrite100kLinks)->Unit(benchmark::kMillisecond);

void BM_SceneWrite100kUnknownMembers(benchmark::State& state) { write(state, wideUnknownText()); }
BENCHMARK(BM_SceneWrite100kUnknownMembers)->Unit(benchmark::kMillisecond);

}  // namespace
