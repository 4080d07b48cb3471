// SPDX-License-Identifier: GPL-3.0-or-later
// What a user waits for around the step loop (issue "as fast around the loop as inside it"):
//
// BM_ProcessStart/<program>: one whole process, fork/exec to exit, real time —
//   /0 the C++ hello world of this build (tests/bench/hello, the yardstick),
//   /1 `posturelab-cli --version`, /2 `posturelab-cli run scenes/paper.json --json`,
//   /3 and /4 the same with the program named by POSTURELAB_BENCH_BASELINE_CLI (an earlier
//   build, for before/after in one run; skipped when unset).
//   Counter child_cpu_ms: the child's user + system time (wait4). Targets: /1 ≤ 2 × /0,
//   /2 ≤ 3 × /0.
// BM_SweepRate/<traces>: runSweep over the paper scene, /controller/kp = 3 … 4 in 200 points,
//   one worker, as `posturelab-cli sweep scenes/paper.json --vary /controller/kp=3:4:200
//   --jobs 1` runs them (without writing its table). /0: as the sweep runs without --traces
//   (each run streams into a DiscardingTraceSink); /1: every run keeps its trace for an onRun
//   that does nothing (as `--traces` does before writing, and as every sweep did before).
//   Counters: runs_per_s (wall, the whole run phase), cpu_ms_per_run (process CPU time), loop_bound_runs_per_s (runs / Σ
//   sim_seconds: if nothing but the loops ran) and loop_bound_fraction, their ratio (target ≥ 0.8).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/batch/sweep_runner.hpp"
#include "posturelab/batch/sweep_spec.hpp"
#include "posturelab/io/scene_json.hpp"

extern char** environ;

namespace {

using namespace posturelab;

/// Starts `argv` with its output on /dev/null, waits for it; the child's CPU seconds, or < 0
/// when it could not be started or did not exit with 0.
double runProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1.0;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void BM_ProcessStart(benchmark::State& state) {
  const int row = static_cast<int>(state.range(0));
  std::string cli = POSTURELAB_CLI_PROGRAM;
  if (row >= 3) {
    const char* baseline = std::getenv("POSTURELAB_BENCH_BASELINE_CLI");
    if (baseline == nullptr || *baseline == '\0') {
      state.SkipWithError("set POSTURELAB_BENCH_BASELINE_CLI to an earlier posturelab-cli for this row");
      return;
    }
    cli = baseline;
  }
  const std::string paper = std::string(POSTURELAB_SCENES_DIR) + "/paper.json";
  const std::vector<std::string> command = row == 0 ? std::vector<std::string>{POSTURELAB_HELLO_PROGRAM}
                                           : row % 2 == 1 ? std::vector<std::string>{cli, "--version"}
                                                          : std::vector<std::string>{cli, "run", paper, "--json"};
  double cpu = 0.0;
  for (auto _ : state) {
    const double child = runProcess(command);
    if (child < 0.0) {
      state.SkipWithError(("could not run " + command.front()).c_str());
      return;
    }
    cpu += child;
  }
  state.counters["child_cpu_ms"] = 1e3 * cpu / static_cast<double>(state.iterations());
  const char* labels[] = {"hello world", "cli --version", "cli run paper --json", "baseline cli --version",
                          "baseline cli run paper --json"};
  state.SetLabel(labels[row]);
}

void BM_SweepRate(benchmark::State& state) {
  auto scene = readSceneFile(std::string(POSTURELAB_SCENES_DIR) + "/paper.json");
  auto axis = parseSweepAxis("/controller/kp=3:4:200");
  if (!scene || !axis) {
    state.SkipWithError("the paper scene or the axis did not load");
    return;
  }
  SweepDefinition definition;
  definition.base = *scene;
  definition.axes = {*axis};
  definition.controllers = {scene->scene.controller.type};
  auto grid = SweepGrid::create(std::move(definition));
  if (!grid) {
    state.SkipWithError(grid.error().c_str());
    return;
  }
  SweepRunOptions options;
  options.jobs = 1;
  if (state.range(0) == 1)
    options.onRun = [](long long, const SimulationRun& run) -> Result<std::monostate> {
      benchmark::DoNotOptimize(run.trace.rows());
      return std::monostate{};
    };
  double wall = 0.0, loops = 0.0, runs = 0.0, cpu = 0.0;
  const auto processCpu = [] {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  };
  for (auto _ : state) {
    const double begin = processCpu();
    auto result = runSweep(*grid, options);
    cpu += processCpu() - begin;
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return;
    }
    wall += result->wallSeconds;
    for (const SweepRow& row : result->rows) loops += row.simSeconds;
    runs += static_cast<double>(result->rows.size());
  }
  state.counters["runs_per_s"] = runs / wall;
  state.counters["cpu_ms_per_run"] = 1e3 * cpu / runs;
  state.counters["loop_bound_runs_per_s"] = runs / loops;
  state.counters["loop_bound_fraction"] = loops / wall;
}

}  // namespace

BENCHMARK(BM_ProcessStart)->DenseRange(0, 4)->UseRealTime()->MinTime(1.0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepRate)->Arg(0)->Arg(1)->UseRealTime()->MinTime(3.0)->Unit(benchmark::kMillisecond);
