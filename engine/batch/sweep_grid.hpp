// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The grid of a parameter sweep: a base scene, the `--vary` axes, the controllers and the
/// plant. The grid is the product of the axes' value lists, the first axis varying slowest,
/// the controllers fastest: run r (0-based) is grid point p = r div C under controller
/// r mod C (C controllers), and point p's value indices are p written in the mixed radix of
/// the axis sizes, the last axis the lowest digit. Run r belongs to shard K of N when
/// r mod N = K − 1, so that the shards of one sweep are about equally long whatever the grid.
///
/// The scene of a grid point is the base scene written as a scene file (sceneToJson), each
/// axis' value put at its pointer, and the document read back (parseSceneDocument): every
/// value goes through the file reader's checks, and a refusal names the pointer.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"
#include "posturelab/batch/sweep_spec.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/model/simulation_settings.hpp"

namespace posturelab {

/// Most runs one sweep may have (its table is kept in memory: ≈ 300 bytes a run, 300 MB here).
inline constexpr long long kMaxSweepRuns = 1000000;

/// Shard K of N (1 ≤ K ≤ N).
struct SweepShard {
  int index = 1;  ///< K, 1-based
  int count = 1;  ///< N ≥ 1
  /// Run r belongs to this shard when r mod N = K − 1.
  bool owns(long long run) const { return run % count == index - 1; }
  bool operator==(const SweepShard&) const = default;
};

/// Parses "K/N" (1 ≤ K ≤ N ≤ kMaxSweepRuns).
Result<SweepShard> parseSweepShard(const std::string& text);

/// What is swept.
struct SweepDefinition {
  SceneFile base;                           ///< the scene every grid point starts from, in its file's form
  std::string sceneLabel;                   ///< where it came from (a path), for the table's notes
  std::vector<SweepAxis> axes;              ///< may be empty (one grid point: the base scene)
  std::vector<ControllerType> controllers;  ///< ≥ 1, in the order run
  std::optional<PlantType> plant;           ///< overrides every scene's simulation.plant
};

/// A checked sweep grid: every grid point's scene has been built and validated.
class SweepGrid {
 public:
  /// Builds every grid point's scene and checks it (the file reader's checks, the arm and
  /// gains); fails on the first bad one naming its pointer and value. Pointers must name a key
  /// of the base scene as written out (unknown keys would be kept silently, not swept).
  static Result<SweepGrid> create(SweepDefinition definition);

  const SweepDefinition& definition() const { return definition_; }
  long long points() const { return points_; }
  long long runs() const { return points_ * static_cast<long long>(definition_.controllers.size()); }
  /// The grid point of run r.
  long long pointOfRun(long long run) const {
    return run / static_cast<long long>(definition_.controllers.size());
  }
  ControllerType controllerOfRun(long long run) const {
    return definition_.controllers[static_cast<std::size_t>(
        run % static_cast<long long>(definition_.controllers.size()))];
  }
  /// The index into each axis' values of grid point p, first axis first.
  std::vector<int> valueIndices(long long point) const;
  /// The labels of grid point p's values, one per axis.
  std::vector<std::string> valueLabels(long long point) const;
  /// The scene of grid point p (already validated by create(), rebuilt on each call from the
  /// parsed base document).
  Result<Scene> sceneAt(long long point) const;
  /// The runs of a shard, increasing.
  std::vector<long long> shardRuns(const SweepShard& shard) const;
  /// 16 hex digits identifying the base scene, the axes, the controllers and the plant
  /// (FNV-1a 64 of their canonical text): shards of one sweep have the same fingerprint.
  const std::string& fingerprint() const { return fingerprint_; }
  /// The base scene as written out (the document every grid point is made from).
  const std::string& baseJson() const { return baseJson_; }

 private:
  SweepGrid() = default;
  SweepDefinition definition_;
  long long points_ = 1;
  std::string baseJson_;
  /// baseJson_ parsed once: each sceneAt copies it instead of parsing the text again.
  std::shared_ptr<const nlohmann::ordered_json> baseDocument_;
  std::string fingerprint_;
};

}  // namespace posturelab
