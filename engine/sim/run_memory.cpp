// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/sim/run_memory.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "posturelab/sim/simulation.hpp"
#include "posturelab/sim/trace.hpp"

namespace posturelab {
namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

/// a·b, saturating at 2^64 − 1.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > kSaturated / a) return kSaturated;
  return a * b;
}

std::uint64_t plus(std::uint64_t a, std::uint64_t b) { return a > kSaturated - b ? kSaturated : a + b; }

/// Bytes per link of everything besides the trace: the model and plant arrays, the
/// dynamics workspace, Jλ and its pseudo-inverse, the desired state, the controller's
/// vectors (a few dozen doubles each), the Box2D bodies when that plant is used. Generous.
constexpr std::uint64_t kWorkspaceBytesPerLink = 4096;
/// Fixed cost of a run besides the per-link parts (the stability estimate's ≤ 300 × 300
/// matrices, code, small objects) [bytes].
constexpr std::uint64_t kWorkspaceBytesFixed = std::uint64_t{32} << 20;

std::string twoDigits(double value, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, value < 10.0 ? "%.1f %s" : "%.0f %s", value, unit);
  std::string result = text;
  // "2.0 GiB" reads better as "2 GiB".
  const auto zero = result.find(".0 ");
  if (zero != std::string::npos) result.erase(zero, 2);
  return result;
}

}  // namespace

std::uint64_t RunMemoryEstimate::total() const { return plus(plus(trace, table), workspace); }

RunMemoryEstimate estimateRunMemory(const Scene& scene, int controllers, TraceStorage storage) {
  RunMemoryEstimate estimate;
  estimate.runs = std::max(1, controllers);
  estimate.storage = storage;
  const double dt = scene.simulation.dt;
  const double ratio = dt > 0.0 ? scene.timing.duration / dt : 0.0;
  const double steps = std::isfinite(ratio) ? std::max(1.0, std::round(ratio)) : 1e19;
  const std::uint64_t runRows = steps >= 1e19 ? kSaturated : static_cast<std::uint64_t>(steps) + 1;
  estimate.traceRows = storage == TraceStorage::Streamed
                           ? std::min(runRows, static_cast<std::uint64_t>(streamBlockRows(static_cast<int>(
                                                   std::min<std::size_t>(scene.arm.definition.links.size(), 1u << 30)))))
                           : runRows;
  const auto n = static_cast<std::uint64_t>(scene.arm.definition.links.size());
  // The off-line table (FeedforwardTable::bytes): built only while it is small.
  const std::uint64_t table = times(runRows, times(plus(times(4, n), 8), sizeof(double)));
  estimate.table = table <= kAutomaticTableBytes ? table : 0;
  estimate.traceColumns = plus(times(kJointGroups, n), kTraceFixedColumns + kTraceContactColumns);
  const std::uint64_t oneTrace = times(times(estimate.traceRows, estimate.traceColumns), sizeof(double));
  estimate.trace = times(oneTrace, static_cast<std::uint64_t>(std::max(1, controllers)));
  estimate.workspace = plus(times(times(n, kWorkspaceBytesPerLink), static_cast<std::uint64_t>(std::max(1, controllers))),
                            kWorkspaceBytesFixed);
  return estimate;
}

Result<std::monostate> checkRunMemory(const RunMemoryEstimate& estimate, std::uint64_t limit, const std::string& raise) {
  if (estimate.total() <= limit) return std::monostate{};
  std::string message = "needs ≈ " + formatBytes(estimate.total());
  message += std::string(estimate.runs > 1 ? " for the traces (" + std::to_string(estimate.runs) + " × " : " for the trace (") +
             std::to_string(estimate.traceRows) +
             (estimate.storage == TraceStorage::Streamed ? " rows held while streaming × " : " rows × ") +
             std::to_string(estimate.traceColumns) + " columns)";
  message += "; the limit is " + formatBinaryBytes(limit) + ": raise " + raise +
             ", or use a larger /simulation/dt, a shorter /timing/duration or fewer links";
  return fail(FailureKind::Memory, message);
}

std::string formatBytes(std::uint64_t bytes) {
  const double b = static_cast<double>(bytes);
  if (b >= 1e12) return twoDigits(b / 1e12, "TB");
  if (b >= 1e9) return twoDigits(b / 1e9, "GB");
  if (b >= 1e6) return twoDigits(b / 1e6, "MB");
  if (b >= 1e3) return twoDigits(b / 1e3, "kB");
  return std::to_string(bytes) + " B";
}

std::string formatBinaryBytes(std::uint64_t bytes) {
  const double b = static_cast<double>(bytes);
  if (b >= 0x1p40) return twoDigits(b / 0x1p40, "TiB");
  if (b >= 0x1p30) return twoDigits(b / 0x1p30, "GiB");
  if (b >= 0x1p20) return twoDigits(b / 0x1p20, "MiB");
  if (b >= 0x1p10) return twoDigits(b / 0x1p10, "KiB");
  return std::to_string(bytes) + " B";
}

Result<std::uint64_t> parseMemorySize(const std::string& text) {
  const std::string usage = "expected a size such as 2G, 1.5GiB, 500MB or a number of bytes, got '" + text + "'";
  std::size_t end = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &end);
  } catch (const std::exception&) {
    return fail(usage);
  }
  std::string unit = text.substr(end);
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  double scale = 0.0;
  struct Unit {
    const char* name;
    double scale;
  };
  static constexpr Unit kUnits[] = {
      {"", 1.0},        {"b", 1.0},       {"k", 0x1p10},  {"kib", 0x1p10}, {"kb", 1e3},   {"m", 0x1p20},
      {"mib", 0x1p20},  {"mb", 1e6},      {"g", 0x1p30},  {"gib", 0x1p30}, {"gb", 1e9},   {"t", 0x1p40},
      {"tib", 0x1p40},  {"tb", 1e12},
  };
  for (const Unit& u : kUnits)
    if (unit == u.name) scale = u.scale;
  if (scale == 0.0 || !std::isfinite(value) || value <= 0.0) return fail(usage);
  const double bytes = value * scale;
  if (!(bytes < 0x1p63)) return fail("'" + text + "' is larger than any memory");
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace posturelab
