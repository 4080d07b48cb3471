// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/kept_runs.hpp"

#include <ostream>

#include "app/cli/cli.hpp"
#include "posturelab/sim/run_memory.hpp"

namespace posturelab::cli {

Result<SceneRuns> runKeepingTraces(const Scene& scene, const std::vector<ControllerType>& controllers,
                                   std::uint64_t memoryLimit, const std::string& scenePath,
                                   const std::function<void(long long, long long)>& progress) {
  if (auto fits = checkRunMemory(estimateRunMemory(scene, static_cast<int>(controllers.size()), TraceStorage::Memory),
                                 memoryLimit);
      !fits)
    return fail((scenePath == "-" ? std::string("standard input") : scenePath) + ": " + fits.error());
  RunSceneOptions options;
  options.memoryLimit = memoryLimit;
  options.control.progress = progress;
  auto ran = runScene(scene, controllers, options);
  if (!ran) return ran.failure();
  if (!ran->failures.empty()) return fail(ran->failures.front().kind, ran->failures.front().reason);
  return ran;
}

int unfinishedRunsExit(const std::vector<SimulationRun>& runs, const std::string& program, std::ostream& err) {
  int code = kExitOk;
  for (const SimulationRun& run : runs) {
    if (run.outcome.status == RunStatus::Ok || run.outcome.status == RunStatus::Collision) continue;
    err << program << ": " << toString(run.controller) << ": " << run.outcome.message << "\n";
    code = kExitFailure;
  }
  return code;
}

}  // namespace posturelab::cli
