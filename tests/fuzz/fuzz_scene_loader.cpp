// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// libFuzzer target for the scene loader: posturelab::parseScene on arbitrary bytes.
/// Besides "no crash, no sanitizer report", every accepted scene must survive the
/// round trip promised by engine/io/scene_json.hpp: sceneToJson(parse(text)) parses again
/// and prints the same text (load → save → load gives an equal Scene, bit for bit).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "posturelab/io/scene_json.hpp"

namespace {

/// Stops the run with a message; libFuzzer keeps the input as a crash artifact.
[[noreturn]] void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scene_loader: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto scene = posturelab::parseScene(text);
  if (!scene) {
    if (scene.error().empty()) violated("rejected a scene without a message", std::string(text));
    if (scene.error().find('\n') != std::string::npos) violated("a refusal of more than one line", scene.error());
    return 0;
  }
  const std::string saved = posturelab::sceneToJson(*scene);
  const auto reloaded = posturelab::parseScene(saved);
  if (!reloaded) violated("a saved scene does not load again", reloaded.error() + "\n" + saved);
  const std::string resaved = posturelab::sceneToJson(*reloaded);
  if (resaved != saved) violated("save → load → save changed the text", saved + "\n---\n" + resaved);
  return 0;
}
