// SPDX-License-Identifier: GPL-3.0-or-later
// What a user waits for around the step loop (issue "as fast around the loop as inside it"):
//
// BM_ProcessStart/<program>: one whole process, fork/exec to exit, real time —
//   /0 the C++ hello world of this build (tests/bench/hello, the yardstick),
//   /1 `posturelab-cli --version`, /2 `posturelab-cli run scenes/paper.json --json`,
//   /3 and /4 the same with the program named by POSTURELAB_BENCH_BASELINE_CLI (an earlier
//   build, for before/after in one run; skipped when unset).
//   Counter child_cpu_ms: the child's user + system time (wait4). Targets: /1 ≤ 2 × /0,
//   /2 ≤ 3 × /0. (No peak memory here: a child started by posix_spawn reports the parent's
//   resident set as its own ru_maxrss; `/usr/bin/time -v` gives the CLI's.)
// BM_PythonSimulate/<module>: a python3 process that times `posturelab.simulate(scene)` on the
//   paper scene (feedforward) 50 times after one warm-up, time.thread_time() around each call,
//   /0 with this build's module, /1 with the module in POSTURELAB_BENCH_BASELINE_PYTHONPATH (an
//   earlier build's python/ folder; skipped when unset). Counters: simulate_cpu_ms (median),
//   loop_ms (median of the runs' own sim_seconds), loop_ratio = their ratio (target ≤ 1.25),
//   peak_mib: the python3 process's largest resident set after its exec (VmHWM).
// BM_SweepRate/<traces>: runSweep over the paper scene, /controller/kp = 3 … 4 in 200 points,
//   one worker, as `posturelab-cli sweep scenes/paper.json --vary /controller/kp=3:4:200
//   --jobs 1` runs them (without writing its table). /0: as the sweep runs without --traces
//   (each run streams into a DiscardingTraceSink); /1: every run keeps its trace for an onRun
//   that does nothing (as `--traces` does before writing, and as every sweep did before).
//   Counters: runs_per_s (wall, the whole run phase), cpu_ms_per_run (process CPU time), loop_bound_runs_per_s (runs / Σ
//   sim_seconds: if nothing but the loops ran) and loop_bound_fraction, their ratio (target ≥ 0.8);
//   peak_mib: this benchmark process's largest resident set so far.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/batch/sweep_runner.hpp"
#include "posturelab/batch/sweep_spec.hpp"
#include "posturelab/io/scene_json.hpp"

extern char** environ;

namespace {

using namespace posturelab;

/// What a finished child process cost.
struct ChildCost {
  double cpuSeconds = 0.0;  ///< user + system [s]
  std::string output;       ///< its standard output, when asked for
};

/// Starts `args` with its standard error (and its output, unless `captureOutput`) on /dev/null
/// and waits for it; nullopt when it could not be started or did not exit with 0.
std::optional<ChildCost> runProcess(const std::vector<std::string>& args, bool captureOutput = false) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int pipeEnds[2] = {-1, -1};
  if (captureOutput && pipe(pipeEnds) != 0) return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (captureOutput) {
    posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], 1);
    posix_spawn_file_actions_addclose(&actions, pipeEnds[0]);
    posix_spawn_file_actions_addclose(&actions, pipeEnds[1]);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ChildCost cost;
  if (captureOutput) {
    close(pipeEnds[1]);
    if (spawned == 0) {
      char buffer[4096];
      for (ssize_t got; (got = read(pipeEnds[0], buffer, sizeof buffer)) > 0;) cost.output.append(buffer, static_cast<std::size_t>(got));
    }
    close(pipeEnds[0]);
  }
  if (spawned != 0) return std::nullopt;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  cost.cpuSeconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return cost;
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
    const auto child = runProcess(command);
    if (!child) {
      state.SkipWithError(("could not run " + command.front()).c_str());
      return;
    }
    cpu += child->cpuSeconds;
  }
  state.counters["child_cpu_ms"] = 1e3 * cpu / static_cast<double>(state.iterations());
  const char* labels[] = {"hello world", "cli --version", "cli run paper --json", "baseline cli --version",
                          "baseline cli run paper --json"};
  state.SetLabel(labels[row]);
}

/// The Python row's script: argv[1] the scene; prints the median CPU time of simulate and the
/// median sim_seconds of its runs [s], and its own peak resident set (VmHWM) [kB].
constexpr const char* kPythonSimulateScript = R"(
import statistics, sys, time
import posturelab
scene = posturelab.load_scene(sys.argv[1])
posturelab.simulate(scene)
calls, loops = [], []
for _ in range(50):
    begin = time.thread_time()
    run = posturelab.simulate(scene)
    calls.append(time.thread_time() - begin)
    loops.append(run.summary["sim_seconds"])
peak = [line.split()[1] for line in open("/proc/self/status") if line.startswith("VmHWM:")][0]
print(repr(statistics.median(calls)), repr(statistics.median(loops)), peak)
)";

void BM_PythonSimulate(benchmark::State& state) {
#if defined(POSTURELAB_PYTHON_PROGRAM) && defined(POSTURELAB_PYTHON_DIR)
  std::string modules = POSTURELAB_PYTHON_DIR;
  if (state.range(0) == 1) {
    const char* baseline = std::getenv("POSTURELAB_BENCH_BASELINE_PYTHONPATH");
    if (baseline == nullptr || *baseline == '\0') {
      state.SkipWithError("set POSTURELAB_BENCH_BASELINE_PYTHONPATH to an earlier build's python/ folder for this row");
      return;
    }
    modules = baseline;
  }
  // python3 -c: sys.path[0] is the working directory; the module folder goes first.
  const std::string script = "import sys; sys.path.insert(0, " + std::string("'") + modules + "')\n" + kPythonSimulateScript;
  const std::vector<std::string> command{POSTURELAB_PYTHON_PROGRAM, "-c", script,
                                         std::string(POSTURELAB_SCENES_DIR) + "/paper.json"};
  std::vector<double> calls, loops;
  double peak = 0.0;
  for (auto _ : state) {
    const auto child = runProcess(command, true);
    double call = 0.0, loop = 0.0, peakKiB = 0.0;
    std::istringstream printed(child ? child->output : std::string());
    if (!child || !(printed >> call >> loop >> peakKiB)) {
      state.SkipWithError(("python3 could not simulate the paper scene with the module in " + modules).c_str());
      return;
    }
    calls.push_back(call);
    loops.push_back(loop);
    peak = std::max(peak, peakKiB / 1024.0);
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  state.counters["simulate_cpu_ms"] = 1e3 * median(calls);
  state.counters["loop_ms"] = 1e3 * median(loops);
  state.counters["loop_ratio"] = median(calls) / median(loops);
  state.counters["peak_mib"] = peak;
  state.SetLabel(state.range(0) == 0 ? "this build's module" : "baseline module");
#else
  state.SkipWithError("built without the Python module");
#endif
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
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  state.counters["peak_mib"] = static_cast<double>(self.ru_maxrss) / 1024.0;
}

}  // namespace

BENCHMARK(BM_ProcessStart)->DenseRange(0, 4)->UseRealTime()->MinTime(1.0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PythonSimulate)->Arg(0)->Arg(1)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepRate)->Arg(0)->Arg(1)->UseRealTime()->MinTime(3.0)->Unit(benchmark::kMillisecond);
