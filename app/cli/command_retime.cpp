// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli retime: the fastest timing of the scene's path within its motors' limits.
#include <memory>
#include <optional>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/json_output.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/sim/scene_timing.hpp"

namespace posturelab::cli {
namespace {

struct RetimeOptions {
  std::string scenePath;
  std::string outPath;                  ///< OUT.json: the scene with the time-optimal timing
  std::optional<double> torqueFraction;  ///< f; the scene's timing.torque_fraction when not given
  int grid = kDefaultRetimeGrid;
};

int runRetime(const RetimeOptions& options, const CommandIo& io) {
  auto file = loadSceneFileArgument(options.scenePath, io.in);
  if (!file) {
    io.err << "posturelab-cli retime: " << file.error() << "\n";
    return exitCodeOf(file.errorKind());
  }
  if (!file->scene.arm.torqueLimit && !file->scene.arm.speedLimit) {
    io.err << "posturelab-cli retime: /arm/torque_limit: the scene gives no torque limit (nor /arm/speed_limit) to "
              "time its path within\n";
    return kExitBadInput;
  }
  if (file->scene.arm.torqueLimit)
    for (const auto& link : file->scene.arm.definition.links)
      if (link.friction != 0.0) {
        io.err << "posturelab-cli retime: /arm: the time-optimal timing does not model joint friction yet\n";
        return kExitBadInput;
      }
  const auto retimed = retimeScene(file->scene, options.grid, options.torqueFraction);
  if (!retimed) {
    io.err << "posturelab-cli retime: " << retimed.error() << "\n";
    return exitCodeOf(retimed.errorKind());
  }
  SceneFile output = *file;  // the input's unknown keys are written back
  output.scene.timing.profile = TimingProfile::TimeOptimal;
  output.scene.timing.torqueFraction = options.torqueFraction.value_or(file->scene.timing.torqueFraction);
  output.scene.timing.duration = retimed->duration;
  if (const auto valid = validateSceneFile(output); !valid) {
    io.err << "posturelab-cli retime: the retimed scene does not validate: " << valid.error() << "\n";
    return kExitBadInput;
  }
  if (const auto saved = saveSceneFile(output, options.outPath); !saved) {
    io.err << "posturelab-cli retime: " << saved.error() << "\n";
    return kExitFailure;
  }
  nlohmann::json limiting = nlohmann::json::array();
  for (const LimitingInterval& interval : retimed->limiting)
    limiting.push_back({{"z", {interval.zBegin, interval.zEnd}},
                        {"joint", interval.joint + 1},
                        {"limit", interval.kind == LimitKind::Torque ? "torque" : "speed"}});
  printJson(io.out, {
                        {"duration", retimed->duration},
                        {"bang_bang_duration", retimed->bangBangDuration},
                        {"torque_fraction", output.scene.timing.torqueFraction},
                        {"grid", retimed->grid},
                        {"limiting", limiting},
                        {"out", options.outPath},
                    });
  return kExitOk;
}

}  // namespace

CommandAction defineRetime(CLI::App& command) {
  auto options = std::make_shared<RetimeOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--out", options->outPath, "write the scene with the time-optimal timing")
      ->option_text("OUT.json")
      ->required();
  command.add_option("--torque-fraction", options->torqueFraction,
                     "share f of arm.torque_limit the feedforward torque may use, 0 < f <= 1 (default: the "
                     "scene's timing.torque_fraction, else 1)")
      ->option_text("F")
      ->check(numberBetween(1e-9, 1.0, ""));
  command.add_option("--grid", options->grid, "grid intervals N along the path")
      ->option_text("N")
      ->default_str(std::to_string(kDefaultRetimeGrid))
      ->check(integerBetween(kMinRetimeGrid, kMaxRetimeGrid));
  command.footer(
      "Writes the scene with timing {profile: time-optimal, torque_fraction: F, duration: T} (T informative: "
      "the profile recomputes it) and prints JSON: duration, bang_bang_duration (the paper's bang-bang "
      "timing within the same limits), grid, limiting (z intervals and the joint whose limit binds). "
      "Exit 1 when the path cannot be timed, 2 on bad input; nothing is written on failure.");
  return [options](const CommandIo& io) { return runRetime(*options, io); };
}

}  // namespace posturelab::cli
