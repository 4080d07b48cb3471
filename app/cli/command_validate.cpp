// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli validate: checks a scene file and sums it up in one line.
#include <memory>
#include <ostream>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/run_memory.hpp"

namespace posturelab::cli {
namespace {

std::string gainText(const GainValue& gain) {
  if (const auto* number = std::get_if<double>(&gain)) {
    std::ostringstream text;
    text << *number;
    return text.str();
  }
  return "per-joint[" + std::to_string(std::get<std::vector<double>>(gain).size()) + "]";
}

nlohmann::json gainJson(const GainValue& gain) {
  if (const auto* number = std::get_if<double>(&gain)) return *number;
  return std::get<std::vector<double>>(gain);
}

/// The --json document of a valid scene: what the one-line summary says, as numbers and names.
nlohmann::ordered_json summaryJson(const std::string& path, const Scene& s) {
  nlohmann::ordered_json document;
  document["file"] = path;
  document["valid"] = true;
  document["name"] = s.name;
  document["links"] = s.links();
  document["arm_length"] = s.linkLengths().sum();
  document["waypoints"] = s.path.waypoints.size();
  document["interpolation"] = std::string(toString(s.path.interpolation));
  document["profile"] = std::string(toString(s.timing.profile));
  document["duration"] = s.timing.duration;
  document["controller"] = std::string(toString(s.controller.type));
  document["kp"] = gainJson(s.controller.kp);
  document["kv"] = gainJson(s.controller.kv);
  document["integrator"] = std::string(toString(s.simulation.integrator));
  document["dt"] = s.simulation.dt;
  document["plant"] = std::string(toString(s.simulation.plant));
  document["gravity"] = s.arm.definition.gravity;
  document["obstacles"] = s.obstacles.size();
  return document;
}

int runValidate(const std::string& path, bool json, const std::string& memoryLimit, const CommandIo& io) {
  const auto scene = loadSceneArgument(path, io.in);
  if (!scene) {
    if (json) io.out << nlohmann::ordered_json{{"file", path}, {"valid", false}, {"error", scene.error()}}.dump() << "\n";
    io.err << "posturelab-cli validate: " << scene.error() << "\n";
    return kExitBadInput;
  }
  // What validate accepts, run (with the scene's controller) can hold in memory; a scene that
  // fits only streamed (run --out without --plots) is refused with what streaming needs.
  if (auto fits = checkRunMemory(estimateRunMemory(*scene), memoryLimitOf(memoryLimit)); !fits) {
    std::string message = (path == "-" ? "standard input" : path) + ": " + fits.error();
    const RunMemoryEstimate streamed = estimateRunMemory(*scene, 1, TraceStorage::Streamed);
    if (streamed.total() <= memoryLimitOf(memoryLimit))
      message += "; run --out DIR (without --plots) streams the trace to its file and needs ≈ " +
                 formatBytes(streamed.total());
    if (json) io.out << nlohmann::ordered_json{{"file", path}, {"valid", false}, {"error", message}}.dump() << "\n";
    io.err << "posturelab-cli validate: " << message << "\n";
    return kExitBadInput;
  }
  const Scene& s = *scene;
  if (json) {
    io.out << summaryJson(path, s).dump() << "\n";
    return kExitOk;
  }
  std::ostringstream line;
  line << path << ": valid; name \"" << s.name << "\", " << s.links() << " links (length "
       << s.linkLengths().sum() << " m), " << s.path.waypoints.size() << " waypoints ("
       << toString(s.path.interpolation) << "), " << toString(s.timing.profile) << " " << s.timing.duration
       << " s, " << toString(s.controller.type) << " kp " << gainText(s.controller.kp) << " kv "
       << gainText(s.controller.kv) << ", " << toString(s.simulation.integrator) << " dt " << s.simulation.dt
       << " s, plant " << toString(s.simulation.plant) << ", gravity " << s.arm.definition.gravity << ", "
       << s.obstacles.size() << " obstacles";
  io.out << line.str() << "\n";
  return kExitOk;
}

}  // namespace

CommandAction defineValidate(CLI::App& command) {
  struct ValidateOptions {
    std::string path;
    bool json = false;
    std::string memoryLimit;  ///< empty: the default budget
  };
  auto options = std::make_shared<ValidateOptions>();
  addSceneArgument(command, options->path);
  command.add_flag("--json", options->json,
                   "print one JSON object instead: {\"file\", \"valid\": true, \"name\", \"links\", "
                   "\"arm_length\", \"waypoints\", …}, or {\"file\", \"valid\": false, \"error\"}");
  addMemoryLimitOption(command, options->memoryLimit);
  command.footer("Exit 0 with a one-line summary on stdout, or 2 with the key (a JSON pointer) "
                 "and the reason on stderr; a scene whose run would not fit --memory-limit is refused "
                 "with the estimate.");
  return [options](const CommandIo& io) { return runValidate(options->path, options->json, options->memoryLimit, io); };
}

}  // namespace posturelab::cli
