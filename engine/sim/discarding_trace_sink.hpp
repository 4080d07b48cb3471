// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A TraceSink that keeps no rows: for a run whose caller needs its summary, status and
/// stability estimate but not its trace (`posturelab-cli run` without --out, a sweep without
/// --traces). A streamed run (SimulationOptions::traceSink) holds one block of
/// streamBlockRows(n) rows instead of all N + 1 and keeps no ContactLog, and its summary is
/// gathered row by row in the same order as summarize() does, so the same numbers. For the
/// paper scene (n = 10, N = 1600) that is 0.18 MB in place of 1.1 MB allocated and zeroed per run.

#include "posturelab/sim/trace.hpp"

namespace posturelab {

/// Drops every block it is handed (see @file).
class DiscardingTraceSink final : public TraceSink {
 public:
  void write(const Trace&, int) override {}
};

}  // namespace posturelab
