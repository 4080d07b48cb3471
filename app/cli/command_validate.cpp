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

int runValidate(const std::string& path, const CommandIo& io) {
  const auto scene = loadSceneArgument(path, io.in);
  if (!scene) {
    io.err << "posturelab-cli validate: " << scene.error() << "\n";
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
  auto path = std::make_shared<std::string>();
  addSceneArgument(command, *path);
  command.footer("Exit 0 with a one-line summary on stdout, or 2 with the key (a JSON pointer) "
                 "and the reason on stderr.");
  return [path](const CommandIo& io) { return runValidate(*path, io); };
}

}  // namespace posturelab::cli
