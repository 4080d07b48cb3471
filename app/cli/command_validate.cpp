// SPDX-License-Identifier: GPL-3.0-or-later
#include <ostream>
#include <sstream>
#include <variant>

#include "app/cli/arguments.hpp"
#include "app/cli/cli.hpp"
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

}  // namespace

int commandValidate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const auto parsed = Arguments::parse(args, {});
  if (!parsed) {
    err << "posturelab-cli validate: " << parsed.error() << "\n";
    return kExitBadInput;
  }
  if (parsed->positional().size() != 1) {
    err << "posturelab-cli validate: expected one scene file, got " << parsed->positional().size()
        << " (usage: posturelab-cli validate SCENE)\n";
    return kExitBadInput;
  }
  const std::string& path = parsed->positional().front();
  const auto scene = loadSceneFile(path);
  if (!scene) {
    err << "posturelab-cli validate: " << scene.error() << "\n";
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
  out << line.str() << "\n";
  return kExitOk;
}

}  // namespace posturelab::cli
