// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The memory a run of a scene needs, estimated before anything is allocated, and the budget
/// it is held to. A run kept in memory holds its whole trace: (N + 1) rows × (16 + 7n + 3)
/// doubles per controller (engine/sim/trace.hpp); a streamed run (SimulationOptions::traceSink)
/// holds one block of streamBlockRows(n) ≤ 256 rows (≤ 4 MiB unless one row is larger), whatever N. Plus O(n) workspaces, and the path's
/// off-line table ((N + 1)·(4n + 8) doubles, built only up to kAutomaticTableBytes). Whatever validation accepts must
/// either fit the budget or be refused up front with the estimate — never a std::bad_alloc
/// half way through the run.

#include <cstdint>
#include <string>
#include <variant>

#include "posturelab/core/result.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab {

/// The default budget of one command or GUI run [bytes] (2 GiB).
inline constexpr std::uint64_t kDefaultMemoryLimit = std::uint64_t{2} << 30;

/// Where a run's trace rows are held.
enum class TraceStorage {
  Memory,    ///< every row, until the end (the GUI, plots, run without --out)
  Streamed,  ///< one block of rows at a time, the rest already in a file (run --out)
};

/// What a run needs, in parts [bytes].
struct RunMemoryEstimate {
  int runs = 1;                    ///< traces kept side by side (controllers)
  TraceStorage storage = TraceStorage::Memory;
  std::uint64_t traceRows = 0;     ///< rows held per controller: N + 1, or streamBlockRows(n) streamed
  std::uint64_t traceColumns = 0;  ///< 16 + 7n + 3
  std::uint64_t trace = 0;         ///< all traces: controllers × rows × columns × 8
  std::uint64_t table = 0;         ///< the path's off-line table, once (0 when too large to build)
  std::uint64_t workspace = 0;     ///< models, plant, controller, trajectory: O(n)
  std::uint64_t total() const;
};

/// The estimate for `controllers` runs of `scene` kept side by side (CLI `run --controller
/// all` keeps 4; the GUI's compare mode as many). The scene need not be valid; counts are
/// taken as they are (no overflow: saturates at 2^64 − 1).
RunMemoryEstimate estimateRunMemory(const Scene& scene, int controllers = 1,
                                    TraceStorage storage = TraceStorage::Memory);

/// Ok when `estimate.total() ≤ limit`; otherwise one line with the estimate and the limit,
/// e.g. "needs ≈ 7.2 GB for the trace (10000001 rows × 89 columns); the limit is 2 GiB:
/// raise --memory-limit, or use a larger /simulation/dt, a shorter /timing/duration or
/// fewer links". `raise` is what to tell the user to raise (e.g. "--memory-limit").
Result<std::monostate> checkRunMemory(const RunMemoryEstimate& estimate, std::uint64_t limit,
                                      const std::string& raise = "--memory-limit");

/// "7.1 GB", "512 MB", "3 kB" (decimal units, two significant digits).
std::string formatBytes(std::uint64_t bytes);
/// "2 GiB", "1.5 GiB", "700 MiB" (binary units, as limits are usually given).
std::string formatBinaryBytes(std::uint64_t bytes);
/// Parses a memory size: a number with an optional unit (B, k/K/kB/KiB, M/MB/MiB, G/GB/GiB,
/// T/TB/TiB; a single letter means binary), e.g. "2G", "1.5GiB", "500MB", "1073741824".
Result<std::uint64_t> parseMemorySize(const std::string& text);

}  // namespace posturelab
