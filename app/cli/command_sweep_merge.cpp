// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli sweep-merge: the shards of a sweep joined into one table.
#include <memory>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/command.hpp"
#include "posturelab/batch/sweep_table.hpp"
#include "posturelab/core/output_lock.hpp"

#include <CLI/CLI.hpp>

namespace posturelab::cli {

CommandAction defineSweepMerge(CLI::App& command) {
  auto directory = std::make_shared<std::string>();
  command.add_option("DIR", *directory, "the folder holding sweep-K-of-N.csv for K = 1 … N")->required();
  command.footer(
      "Writes DIR/sweep.csv (rows ordered by run) and DIR/sweep.json. Refuses, naming the file, "
      "a missing, duplicated or unfinished shard and a shard of another sweep (scene or grid).");
  return [directory](const CommandIo& io) {
    // The merged table is the unsharded sweep's set: one writer at a time (engine/core/output_lock.hpp).
    const auto lock = OutputLock::acquire(*directory, "sweep", "posturelab-cli sweep-merge");
    if (!lock && lock.errorKind() == FailureKind::Busy) {
      io.err << "posturelab-cli sweep-merge: " << lock.error() << "\n";
      return static_cast<int>(exitCodeOf(lock.errorKind()));
    }
    const auto merged = mergeSweepShards(*directory);
    if (!merged) {
      io.err << "posturelab-cli sweep-merge: " << merged.error() << "\n";
      return static_cast<int>(kExitBadInput);
    }
    io.out << merged->tablePath << ": " << merged->rows << " runs from " << merged->shards << " shards\n";
    return static_cast<int>(kExitOk);
  };
}

}  // namespace posturelab::cli
