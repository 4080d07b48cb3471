// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Obstacle maps of the posture space: which postures λ = (a1, a2, α0) put the arm into an
/// obstacle or into itself, and how much room it has — on a grid over (a1, a2) at fixed α0
/// (a "slice"), and along a posture path η(z).
///
/// A slice is a grid of *nodes*, bounds included: a1_i = a1Min + i·(a1Max − a1Min)/(a1Count − 1),
/// a2_j likewise (a count of 1 means the single value a1Min). Cells are stored row by row:
/// index = j·a1Count + i (row j = one a2). Rows are shared among worker threads (std::thread,
/// dynamically: each takes the next free row), each with its own WorldWorkspace, so the
/// result does not depend on the number of threads.

#include <cstdint>
#include <functional>
#include <vector>

#include "posturelab/core/run_control.hpp"
#include "posturelab/core/posture.hpp"
#include "posturelab/kinematics/posture_jacobian.hpp"
#include "posturelab/control/posture_path.hpp"
#include "posturelab/core/result.hpp"
#include "posturelab/world/world.hpp"

namespace posturelab {

/// What a posture does to the arm. An obstacle hit is reported even if the arm also touches itself.
enum class PostureCell : std::uint8_t {
  Free = 0,              ///< no contact at all
  ObstacleHit = 1,       ///< some link touches or overlaps some obstacle
  SelfIntersecting = 2,  ///< no obstacle contact, but two non-adjacent links touch
  NotComputed = 3,       ///< the computation was cancelled before this cell
};

/// The grid of one slice.
struct PostureSliceSpec {
  double alpha0 = 0.0;   ///< fixed α0 [rad]
  double a1Min = -1.5;   ///< [rad]
  double a1Max = 1.5;    ///< [rad] ≥ a1Min
  double a2Min = -1.5;   ///< [rad]
  double a2Max = 1.5;    ///< [rad] ≥ a2Min
  int a1Count = 200;     ///< nodes along a1, ≥ 1
  int a2Count = 200;     ///< nodes along a2 (rows), ≥ 1
};

/// How to compute a slice.
struct PostureSliceOptions {
  int threads = 2;                            ///< worker threads ≥ 1 (2 cores on this machine)
  /// Cancel: checked per row. Progress: (rows finished, rows total) after each finished row,
  /// from a worker thread: it must be thread-safe and quick.
  RunControl control;
};

/// One computed slice.
struct PostureSlice {
  PostureSliceSpec spec;
  std::vector<PostureCell> cells;  ///< a1Count·a2Count, row-major (see @file)
  /// [m] smallest link–obstacle clearance per cell; +∞ without obstacles; NaN only in NotComputed cells
  std::vector<double> clearance;
  int rowsDone = 0;                ///< rows computed (all unless cancelled)
  bool cancelled = false;          ///< stopped by the cancel flag; cells not reached are NotComputed

  double a1At(int i) const;  ///< a1 of column i [rad]
  double a2At(int j) const;  ///< a2 of row j [rad]
  Posture postureAt(int i, int j) const { return {a1At(i), a2At(j), spec.alpha0}; }
  PostureCell cellAt(int i, int j) const { return cells[static_cast<std::size_t>(j) * spec.a1Count + i]; }
  double clearanceAt(int i, int j) const { return clearance[static_cast<std::size_t>(j) * spec.a1Count + i]; }
};

/// Computes a slice; refuses non-finite or reversed bounds, counts < 1, threads < 1, and a map
/// whose link count differs from the world's.
Result<PostureSlice> computePostureSlice(const World& world, const PostureJacobian& map,
                                         const PostureSliceSpec& spec,
                                         const PostureSliceOptions& options = {});

/// One sample of a path.
struct PathClearanceSample {
  double z = 0.0;                             ///< path parameter in [0, 1]
  Posture posture = Posture::Zero();          ///< η(z) [rad]
  PostureCell cell = PostureCell::Free;
  double clearance = 0.0;                     ///< [m], as in a slice cell
};

/// The clearance along η(z) at `samples` ≥ 2 evenly spaced z from 0 to 1 inclusive, so a user
/// sees where the path is tight or blocked.
Result<std::vector<PathClearanceSample>> clearanceAlongPath(const World& world, const PostureJacobian& map,
                                                            const PosturePath& path, int samples);

/// Same for any η: z ↦ posture.
Result<std::vector<PathClearanceSample>> clearanceAlongPath(const World& world, const PostureJacobian& map,
                                                            const std::function<Posture(double)>& eta,
                                                            int samples);

}  // namespace posturelab
