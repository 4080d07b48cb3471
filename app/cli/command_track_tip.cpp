// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli track-tip: a posture path whose desired tip follows a tip polyline.
#include <cmath>
#include <ostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli.hpp"
#include "app/cli/json_output.hpp"
#include "engine/io/scene_json.hpp"
#include "engine/io/tip_path_csv.hpp"
#include "engine/model/scene.hpp"
#include "engine/planning/tip_path_tracker.hpp"

namespace posturelab::cli {
namespace {

int badInput(std::ostream& err, const std::string& message) {
  err << "posturelab-cli track-tip: " << message << "\n";
  return kExitBadInput;
}

/// A number, or null when it is not finite (no obstacles and a short arm: +∞ clearance).
nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

}  // namespace

int commandTrackTip(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const auto parsed = Arguments::parse(args, {{"--tip-path", 1}, {"--clearance", 1}, {"--samples", 1}, {"--out", 1}});
  if (!parsed) return badInput(err, parsed.error());
  if (parsed->positional().size() != 1) return badInput(err, "needs exactly one SCENE file");
  if (!parsed->has("--tip-path")) return badInput(err, "needs --tip-path PATH.csv");
  if (!parsed->has("--out")) return badInput(err, "needs --out OUT.json");

  auto scene = loadSceneFile(parsed->positional().front());
  if (!scene) return badInput(err, scene.error());
  const auto points = loadTipPathCsv(parsed->values("--tip-path").front());
  if (!points) return badInput(err, points.error());

  TipPathRequest request;
  request.points = *points;
  if (parsed->has("--clearance")) {
    const auto clearance = parsed->number("--clearance");
    if (!clearance || *clearance < 0.0)
      return badInput(err, clearance ? "--clearance: must be ≥ 0 m" : clearance.error());
    request.clearance = *clearance;
  }
  if (parsed->has("--samples")) {
    const auto samples = parsed->integer("--samples", 4, 4096);
    if (!samples) return badInput(err, samples.error());
    request.samples = static_cast<int>(*samples);
  }

  const auto tracked = trackTipPath(*scene, request);
  if (!tracked) {
    err << "posturelab-cli " << tracked.error() << "\n";
    return kExitFailure;
  }
  Scene output = *scene;
  output.path.waypoints = tracked->waypoints;
  output.path.interpolation = tracked->interpolation;
  if (const auto valid = validateScene(output); !valid) {
    err << "posturelab-cli track-tip: the tracked scene does not validate: " << valid.error() << "\n";
    return kExitFailure;
  }
  const std::string& path = parsed->values("--out").front();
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

}  // namespace posturelab::cli
