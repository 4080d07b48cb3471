// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What runScene may keep from one call to the next, keyed by the parts of the scene each
/// piece is computed from, so that an edit recomputes only what it touches:
/// - the collision World: the obstacles (shapes and names) and the arm's geometry (links,
///   width, base). A gain, path or timing edit keeps it.
/// - the feedforward table (engine/control/feedforward_torque.hpp): the arm, path, timing and
///   dt. A gain or obstacle edit keeps it.
/// - one run per controller whose motion ignores the obstacles (rigid plant, see
///   engine/run/collision_replay.hpp), keyed by the whole scene but its obstacles and name:
///   an obstacle edit keeps the motion (desired trajectory, feedforward torques, states) and
///   only redoes the collision column against the new World.
/// The workbench keeps one per simulation runner. Thread-safe: runScene's controller threads
/// share it.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"
#include "posturelab/control/feedforward_torque.hpp"
#include "posturelab/control/time_scaling.hpp"
#include "posturelab/model/simulation_settings.hpp"
#include "posturelab/sim/simulation.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab {

/// Reusable results of earlier runScene calls (see @file).
class RunSceneCache {
 public:
  /// A run is kept only when its memory estimate (engine/sim/run_memory.hpp) is at most this
  /// [bytes]: the cache holds one copy of each controller's trace.
  static constexpr std::uint64_t kMaxCachedRunBytes = std::uint64_t{256} << 20;

  /// The scene's collision World (null without obstacles): the one built before when the
  /// obstacles and the arm's geometry are the same, else a new one (counted by worldsBuilt).
  Result<std::shared_ptr<const World>> world(const Scene& scene);
  /// A kept motion and its identity (a serial number from 1, new for every run kept).
  struct Motion {
    std::shared_ptr<const SimulationRun> run;
    std::uint64_t id = 0;
    /// Every row's joint positions (engine/run/collision_replay.hpp rowJointPositions), so
    /// that a replay does no forward kinematics; null when not kept.
    std::shared_ptr<const Eigen::Matrix2Xd> joints;
  };
  /// The run kept for `controller` on `plant` of a scene that differs from `scene` at most in
  /// its obstacles and name; an empty Motion if there is none.
  Motion motion(const Scene& scene, ControllerType controller, PlantType plant) const;
  /// Keeps `run` (a copy) and its rows' joint positions as `controller`'s motion for `scene`
  /// on `plant`; returns its id.
  std::uint64_t keepMotion(const Scene& scene, ControllerType controller, PlantType plant, const SimulationRun& run);

  /// The feedforward table (desired rows and τ_ff off-line) of the scene's arm, path, timing
  /// and dt for controlSteps(scene) steps: the one built before when those are the same, else
  /// a new one (counted by tablesBuilt) along `timing`, the scene's z(t) resolved by the caller
  /// (sceneTimeScaling); null when the scene's arm model is invalid.
  std::shared_ptr<const FeedforwardTable> table(const Scene& scene, const TimeScaling& timing);

  /// Worlds built through world() so far.
  int worldsBuilt() const { return worldsBuilt_.load(); }
  /// Tables built through table() so far.
  int tablesBuilt() const { return tablesBuilt_.load(); }
  /// Runs simulated (not replayed) by runScene with this cache so far.
  int runsSimulated() const { return runsSimulated_.load(); }
  /// Runs answered by replaying a kept motion against new obstacles so far.
  int runsReplayed() const { return runsReplayed_.load(); }
  void countSimulated() { ++runsSimulated_; }
  void countReplayed() { ++runsReplayed_; }

 private:
  struct KeptMotion {
    Scene scene;  ///< the scene without obstacles and name
    ControllerType controller = ControllerType::Feedforward;
    PlantType plant = PlantType::Rigid;
    Motion motion;
  };
  mutable std::mutex mutex_;
  std::uint64_t nextId_ = 1;
  std::optional<Scene> worldKey_;  ///< arm and obstacles of the World kept
  std::shared_ptr<const World> world_;
  std::vector<KeptMotion> motions_;
  std::optional<Scene> tableKey_;  ///< arm, path, timing and simulation of the table kept
  std::shared_ptr<const FeedforwardTable> table_;
  std::atomic<int> tablesBuilt_{0};
  std::atomic<int> worldsBuilt_{0};
  std::atomic<int> runsSimulated_{0};
  std::atomic<int> runsReplayed_{0};
};

}  // namespace posturelab
