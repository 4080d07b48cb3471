// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli validate: checks a scene file and sums it up in one line.
#include <memory>
#include <ostream>
#include <sstream>
#include <variant>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "engine/io/scene_json.hpp"
#include "engine/sim/run_memory.hpp"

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

struct ValidateOptions {
  std::string path;
  std::string memoryLimit;  ///< empty: the default budget
};

int runValidate(const ValidateOptions& options, const CommandIo& io) {
  const std::string& path = options.path;
  const auto scene = loadSceneArgument(path, io.in);
  if (!scene) {
    io.err << "posturelab-cli validate: " << scene.error() << "\n";
    return kExitBadInput;
  }
  // What validate accepts, run (with the scene's controller) can hold in memory.
  if (auto fits = checkRunMemory(estimateRunMemory(*scene), memoryLimitOf(options.memoryLimit)); !fits) {
    io.err << "posturelab-cli validate: " << (path == "-" ? "standard input" : path) << ": " << fits.error() << "\n";
    return kExitBadInput;
  }
  const Scene& s = *scene;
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
  auto options = std::make_shared<ValidateOptions>();
  addSceneArgument(command, options->path);
  addMemoryLimitOption(command, options->memoryLimit);
  command.footer("Exit 0 with a one-line summary on stdout, or 2 with the key (a JSON pointer) "
                 "and the reason on stderr; a scene whose run would not fit --memory-limit is refused "
                 "with the estimate.");
  return [options](const CommandIo& io) { return runValidate(*options, io); };
}

}  // namespace posturelab::cli
