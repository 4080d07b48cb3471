// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/io/scene_json.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "posturelab/core/atomic_file.hpp"
#include "posturelab/io/scene_encoding.hpp"
#include "posturelab/io/scene_json_guard.hpp"
#include "posturelab/io/scene_json_print.hpp"
#include "posturelab/io/scene_reader.hpp"
#include "posturelab/io/scene_writer.hpp"
#include "posturelab/sim/scene_timing.hpp"

namespace posturelab {
namespace {

/// Largest scene file read [bytes]; anything bigger is refused before reading. The largest
/// valid scene (100 000 per-link objects or waypoints) is under 10 MB.
constexpr std::uintmax_t kMaxSceneFileBytes = 64u * 1024u * 1024u;

std::string errnoText() { return std::strerror(errno); }

/// The scene of a read file, its form and unknown keys dropped.
Result<Scene> sceneOf(Result<SceneFile> file) {
  if (!file) return file.failure();
  return std::move(file->scene);
}

std::string printed(const nlohmann::ordered_json& document) {
  std::string out;
  printSceneJson(document, out);
  out += "\n";
  return out;
}

}  // namespace

Result<SceneFile> parseSceneFileDocument(const nlohmann::ordered_json& document, const BeforeRetime& beforeRetime) {
  try {
    auto file = readSceneDocument(document);
    if (!file) return file;
    if (auto valid = validateSceneFile(*file); !valid) return valid.failure();
    if (file->scene.timing.profile == TimingProfile::TimeOptimal) {
      if (beforeRetime)
        if (auto refusal = beforeRetime(file->scene)) return fail(*refusal);
      // The duration of a time-optimal scene is the retimed T (the file's is informative).
      auto resolved = withResolvedTiming(file->scene);
      if (!resolved) {
        const char* pointer = file->scene.arm.torqueLimit ? "/arm/torque_limit" : "/arm/speed_limit";
        return Failure{std::string(pointer) + ": " + resolved.error(), resolved.errorKind()};
      }
      file->scene = std::move(resolved).value();
      // What reads the duration is checked again on the retimed T: a time step longer than the
      // retimed path, or more steps than a run may take, is refused here rather than accepted
      // and then saved into a file that does not load (fuzz_scene_loader's
      // dt_longer_than_the_retimed_duration.json).
      if (auto valid = validateSceneFile(*file); !valid)
        return Failure{valid.error() + " (the retimed duration of this time-optimal path)", valid.errorKind()};
    }
    return file;
  } catch (const std::exception& error) {
    return fail(std::string("scene: ") + error.what());
  }
}

Result<SceneFile> parseSceneFile(std::string_view text, const BeforeRetime& beforeRetime) {
  if (const char* encoding = foreignEncoding(text))
    return fail(std::string("the file is ") + encoding + "; save it as UTF-8");
  const auto document = parseGuardedJson(text);
  if (!document) return document.failure();
  return parseSceneFileDocument(*document, beforeRetime);
}

Result<SceneFile> readSceneFile(const std::string& path, const BeforeRetime& beforeRetime) {
  std::error_code code;
  if (std::filesystem::is_directory(path, code)) return fail(path + ": is a directory, not a scene file");
  const auto size = std::filesystem::file_size(path, code);
  if (code) return fail(path + ": cannot read (" + code.message() + ")");
  if (size > kMaxSceneFileBytes)
    return fail(path + ": " + std::to_string(size) + " bytes, larger than any scene file (limit " +
                std::to_string(kMaxSceneFileBytes) + ")");
  std::ifstream file(path, std::ios::binary);
  if (!file) return fail(path + ": cannot open (" + errnoText() + ")");
  // Read straight into one buffer of the file's size (no stream copies); a file that grows
  // while it is read is cut at the limit and then refused as malformed.
  std::string text(static_cast<std::size_t>(size), '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (file.bad()) return fail(path + ": read error (" + errnoText() + ")");
  text.resize(static_cast<std::size_t>(file.gcount()));
  auto scene = parseSceneFile(text, beforeRetime);
  if (!scene) return fail(path + ": " + scene.error());
  return scene;
}

Result<Scene> parseSceneDocument(const nlohmann::ordered_json& document) { return sceneOf(parseSceneFileDocument(document)); }
Result<Scene> parseScene(std::string_view text) { return sceneOf(parseSceneFile(text)); }
Result<Scene> loadSceneFile(const std::string& path) { return sceneOf(readSceneFile(path)); }

std::string sceneToJson(const SceneFile& file) { return printed(sceneDocument(file.scene, file.form, file.extras)); }
std::string sceneToJson(const Scene& scene) { return printed(sceneDocument(scene, {}, {})); }

Result<std::monostate> saveSceneFile(const Scene& scene, const std::string& path) {
  return writeFileAtomically(path, sceneToJson(scene));
}

Result<std::monostate> saveSceneFile(const SceneFile& file, const std::string& path) {
  return writeFileAtomically(path, sceneToJson(file));
}

}  // namespace posturelab
