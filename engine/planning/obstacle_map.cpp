// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/planning/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

namespace posturelab {
namespace {

double node(double lo, double hi, int count, int k) {
  // x_k = lo + k·(hi − lo)/(count − 1)
  return count > 1 ? lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(count - 1) : lo;
}

PostureCell classify(const WorldSummary& summary) {
  if (summary.obstacleHit) return PostureCell::ObstacleHit;
  if (summary.selfContact) return PostureCell::SelfIntersecting;
  return PostureCell::Free;
}

Result<std::monostate> checkSpec(const PostureSliceSpec& spec) {
  const double values[] = {spec.alpha0, spec.a1Min, spec.a1Max, spec.a2Min, spec.a2Max};
  for (double v : values) {
    if (!std::isfinite(v)) return fail("posture slice: bounds and alpha0 must be finite");
  }
  if (spec.a1Max < spec.a1Min) return fail("posture slice: a1 max is below a1 min");
  if (spec.a2Max < spec.a2Min) return fail("posture slice: a2 max is below a2 min");
  if (spec.a1Count < 1 || spec.a2Count < 1) {
    return fail("posture slice: node counts must be at least 1 (got " + std::to_string(spec.a1Count) +
                " x " + std::to_string(spec.a2Count) + ")");
  }
  return std::monostate{};
}

}  // namespace

double PostureSlice::a1At(int i) const { return node(spec.a1Min, spec.a1Max, spec.a1Count, i); }
double PostureSlice::a2At(int j) const { return node(spec.a2Min, spec.a2Max, spec.a2Count, j); }

Result<PostureSlice> computePostureSlice(const World& world, const PostureJacobian& map,
                                         const PostureSliceSpec& spec, const PostureSliceOptions& options) {
  if (auto ok = checkSpec(spec); !ok) return ok.failure();
  if (options.threads < 1) return fail("posture slice: threads must be at least 1");
  if (map.links() != world.links()) {
    return fail("posture slice: the posture map has " + std::to_string(map.links()) +
                " links, the world " + std::to_string(world.links()));
  }
  PostureSlice slice;
  slice.spec = spec;
  const std::size_t count = static_cast<std::size_t>(spec.a1Count) * static_cast<std::size_t>(spec.a2Count);
  slice.cells.assign(count, PostureCell::NotComputed);
  slice.clearance.assign(count, std::numeric_limits<double>::quiet_NaN());

  std::atomic<int> nextRow{0};
  std::atomic<int> rowsDone{0};
  std::atomic<bool> stopped{false};
  auto work = [&]() {
    WorldWorkspace ws(world);
    for (;;) {
      if (options.control.cancelled()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      const int j = nextRow.fetch_add(1, std::memory_order_relaxed);
      if (j >= spec.a2Count) return;
      const double a2 = slice.a2At(j);
      const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(spec.a1Count);
      for (int i = 0; i < spec.a1Count; ++i) {
        const WorldSummary summary = world.summarize(map, Posture(slice.a1At(i), a2, spec.alpha0), ws);
        slice.cells[row + i] = classify(summary);
        slice.clearance[row + i] = summary.clearance;
      }
      const int done = rowsDone.fetch_add(1, std::memory_order_relaxed) + 1;
      options.control.report(done, spec.a2Count);
    }
  };
  const int helpers = std::min(options.threads, spec.a2Count) - 1;
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(std::max(0, helpers)));
  for (int t = 0; t < helpers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  slice.rowsDone = rowsDone.load();
  slice.cancelled = stopped.load() && slice.rowsDone < spec.a2Count;
  return slice;
}

Result<std::vector<PathClearanceSample>> clearanceAlongPath(const World& world, const PostureJacobian& map,
                                                            const std::function<Posture(double)>& eta,
                                                            int samples) {
  if (samples < 2) return fail("path clearance: at least 2 samples are needed (got " + std::to_string(samples) + ")");
  if (map.links() != world.links()) {
    return fail("path clearance: the posture map has " + std::to_string(map.links()) +
                " links, the world " + std::to_string(world.links()));
  }
  std::vector<PathClearanceSample> result;
  result.reserve(static_cast<std::size_t>(samples));
  WorldWorkspace ws(world);
  for (int k = 0; k < samples; ++k) {
    PathClearanceSample sample;
    sample.z = static_cast<double>(k) / static_cast<double>(samples - 1);
    sample.posture = eta(sample.z);
    if (!sample.posture.allFinite()) {
      return fail("path clearance: the path is not finite at z = " + std::to_string(sample.z));
    }
    const WorldSummary summary = world.summarize(map, sample.posture, ws);
    sample.cell = classify(summary);
    sample.clearance = summary.clearance;
    result.push_back(sample);
  }
  return result;
}

Result<std::vector<PathClearanceSample>> clearanceAlongPath(const World& world, const PostureJacobian& map,
                                                            const PosturePath& path, int samples) {
  return clearanceAlongPath(world, map, [&path](double z) { return path.eta(z); }, samples);
}

}  // namespace posturelab
