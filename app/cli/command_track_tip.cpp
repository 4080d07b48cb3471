// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli track-tip: a posture path whose desired tip follows a tip polyline.
#include <cmath>
#include <memory>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/json_output.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/io/tip_path_csv.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/planning/tip_path_tracker.hpp"

namespace posturelab::cli {
namespace {

struct TrackTipOptions {
  std::string scenePath;
  std::string tipPath;  ///< PATH.csv: header x,y, ≥ 2 rows [m]
  std::string outPath;  ///< OUT.json: the scene with its path replaced
  TipPathRequest request;
};

int badInput(std::ostream& err, const std::string& message) {
  err << "posturelab-cli track-tip: " << message << "\n";
  return kExitBadInput;
}

/// A number, or null when it is not finite (no obstacles and a short arm: +∞ clearance).
nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

int runTrackTip(const TrackTipOptions& options, const CommandIo& io) {
  std::ostream& out = io.out;
  std::ostream& err = io.err;
  auto file = loadSceneFileArgument(options.scenePath, io.in);
  if (!file) return badInput(err, file.error());
  const Scene* scene = &file->scene;
  const auto points = loadTipPathCsv(options.tipPath);
  if (!points) return badInput(err, points.error());

  TipPathRequest request = options.request;
  request.points = *points;
  const auto tracked = trackTipPath(*scene, request);
  if (!tracked) {
    err << "posturelab-cli " << tracked.error() << "\n";
    return kExitFailure;
  }
  SceneFile output = *file;  // the input's unknown keys are written back with the path
  output.scene.path.waypoints = tracked->waypoints;
  output.scene.path.interpolation = tracked->interpolation;
  if (const auto valid = validateSceneFile(output); !valid) {
    err << "posturelab-cli track-tip: the tracked scene does not validate: " << valid.error() << "\n";
    return kExitFailure;
  }
  const std::string& path = options.outPath;
  if (const auto saved = saveSceneFile(output, path); !saved) {
    err << "posturelab-cli track-tip: " << saved.error() << "\n";
    return kExitFailure;
  }

  nlohmann::json changes = nlohmann::json::array();
  for (const BranchChange& change : tracked->branchChanges)
    changes.push_back({{"segment", change.segment + 1}, {"tip", pointJson(change.tip)}});
  printJson(out, {
                     {"points", points->size()},
                     {"waypoints", tracked->waypoints.size()},
                     {"min_clearance", finiteOrNull(tracked->minClearance)},
                     {"max_polyline_deviation", tracked->maxPolylineDeviation},
                     {"alpha0_range", {tracked->alpha0Range.lo, tracked->alpha0Range.hi}},
                     {"plan_seconds", tracked->planSeconds},
                     {"branch_changes", changes},
                     {"out", path},
                 });
  return kExitOk;
}

}  // namespace

CommandAction defineTrackTip(CLI::App& command) {
  auto options = std::make_shared<TrackTipOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--tip-path", options->tipPath,
                     "the tip polyline: CSV with the header x,y and at least 2 rows [m]")
      ->option_text("PATH.csv")
      ->required();
  command.add_option("--out", options->outPath, "write the scene with its path replaced")
      ->option_text("OUT.json")
      ->required();
  command.add_option("--clearance", options->request.clearance,
                     "least gap of every link to obstacles and to itself [m], ≥ 0")
      ->option_text("M")
      ->default_str(CLI::detail::to_string(options->request.clearance))
      ->check(nonNegativeNumber());
  command.add_option("--samples", options->request.samples, "α0 samples per branch at every station")
      ->option_text("K")
      ->default_str(std::to_string(options->request.samples))
      ->check(integerBetween(4, 4096));
  command.footer(
      "The desired tip passes through every point to 1e-6 m and stays within 2 mm between them; "
      "α0 is chosen for the largest clearance. Prints a JSON summary; exit 1 naming the point "
      "or segment if the polyline cannot be tracked.");
  return [options](const CommandIo& io) { return runTrackTip(*options, io); };
}

}  // namespace posturelab::cli
