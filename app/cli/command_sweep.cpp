// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli sweep: a parameter sweep of a scene (all runs, or one shard of them).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/progress_line.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/core/output_lock.hpp"
#include "posturelab/batch/sweep_grid.hpp"
#include "posturelab/batch/sweep_runner.hpp"
#include "posturelab/batch/sweep_table.hpp"
#include "posturelab/io/trace_csv.hpp"

namespace posturelab::cli {
namespace {

constexpr ControllerType kAllControllers[] = {ControllerType::OpenLoop, ControllerType::Pd,
                                              ControllerType::Feedforward, ControllerType::ComputedTorque};

struct SweepOptions {
  std::string scenePath;
  std::vector<std::string> vary;  ///< POINTER=SPEC, first slowest
  std::string controller;         ///< a name, "all", or empty: the scene's
  std::string plant;              ///< a name, or empty: each scene's
  int jobs = 0;                   ///< 0 = the cores
  std::string shard;              ///< "K/N", or empty: all runs
  bool traces = false;
  std::string outDir;
  bool progress = false;          ///< --progress: one updating line instead of a line a second
};

int badInput(std::ostream& err, const std::string& reason) {
  err << "posturelab-cli sweep: " << reason << "\n";
  return kExitBadInput;
}

/// "12/64 runs, 35.2 runs/s, 1.5 s left" on one line of stderr.
void printProgress(std::ostream& err, long long done, long long total, double seconds) {
  char line[160];
  const double rate = seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0;
  if (done > 0 && done < total)
    std::snprintf(line, sizeof line, "sweep: %lld/%lld runs, %.1f runs/s, %.1f s left\n", done, total, rate,
                  static_cast<double>(total - done) / rate);
  else
    std::snprintf(line, sizeof line, "sweep: %lld/%lld runs, %.1f runs/s, %.1f s\n", done, total, rate, seconds);
  err << line << std::flush;
}

int runSweepCommand(const SweepOptions& parsed, const CommandIo& io) {
  std::ostream& err = io.err;
  auto scene = loadSceneFileArgument(parsed.scenePath, io.in);
  if (!scene) return badInput(err, scene.error());

  SweepDefinition definition;
  definition.sceneLabel = parsed.scenePath;
  for (const std::string& text : parsed.vary) {
    auto axis = parseSweepAxis(text);
    if (!axis) return badInput(err, "--vary " + axis.error());
    definition.axes.push_back(std::move(axis.value()));
  }
  if (parsed.controller == "all") {
    definition.controllers.assign(std::begin(kAllControllers), std::end(kAllControllers));
  } else if (parsed.controller.empty()) {
    definition.controllers.push_back(scene->scene.controller.type);
  } else if (const auto type = controllerTypeFromString(parsed.controller)) {
    definition.controllers.push_back(*type);
  } else {
    return badInput(err, "--controller: unknown controller '" + parsed.controller + "'");
  }
  if (!parsed.plant.empty()) {
    const auto type = plantTypeFromString(parsed.plant);
    if (!type) return badInput(err, "--plant: unknown plant '" + parsed.plant + "' (rigid or box2d)");
    definition.plant = *type;
  }
  SweepRunOptions options;
  options.jobs = parsed.jobs;
  if (!parsed.shard.empty()) {
    const auto shard = parseSweepShard(parsed.shard);
    if (!shard) return badInput(err, "--shard " + shard.error());
    options.shard = *shard;
  }
  definition.base = SceneFile(std::move(scene->scene), scene->form);  // the file's form, without its unknown keys
  auto grid = SweepGrid::create(std::move(definition));
  if (!grid) return badInput(err, grid.error());

  const std::filesystem::path directory(parsed.outDir);
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return badInput(err, "--out: cannot create '" + parsed.outDir + "' (" + error.message() + ")");
  // One writer of this table (and its traces) at a time; other shards have their own lock.
  const std::string tableName = sweepTableName(options.shard);
  const auto lock = OutputLock::acquire(parsed.outDir, tableName.substr(0, tableName.rfind('.')), "posturelab-cli sweep");
  if (!lock) {
    err << "posturelab-cli sweep: " << lock.error() << "\n";
    return exitCodeOf(lock.errorKind());
  }
  if (parsed.traces) {
    options.onRun = [&directory](long long run, const SimulationRun& result) {
      return saveTraceCsv(result.trace, (directory / ("trace-" + std::to_string(run) + ".csv")).string());
    };
  }
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  double lastPrinted = -1.0;
  options.progressSeconds = 1.0;
  const bool updating = progressWanted(parsed.progress, err);
  ProgressLine line(err, "sweep", updating);
  options.control.progress = [&](long long done, long long total) {
    if (updating) {
      line.update(done, total);
      return;
    }
    const double now = elapsed();
    if (done == total || now - lastPrinted >= 1.0) {
      printProgress(err, done, total, now);
      lastPrinted = now;
    }
  };
  const long long shardRuns = static_cast<long long>(grid->shardRuns(options.shard).size());
  const auto count = [](long long n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  err << "sweep: " << count(grid->points(), "grid point", "grid points") << " × "
      << count(static_cast<long long>(grid->definition().controllers.size()), "controller", "controllers") << " = "
      << count(grid->runs(), "run", "runs")
      << (options.shard.count > 1 ? "; shard " + parsed.shard + ": " + count(shardRuns, "run", "runs") : std::string())
      << " on " << count(sweepWorkers(options.jobs), "worker", "workers") << "\n";
  auto result = runSweep(*grid, options);
  if (result) line.finish();
  if (!result) {
    err << "posturelab-cli sweep: " << result.error() << "\n";
    return kExitFailure;
  }
  StagedFiles files;
  const std::string table = (directory / tableName).string();
  if (auto staged = files.stage(table, sweepTableCsv(*grid, result->rows)); !staged)
    return badInput(err, staged.error());
  if (auto staged = files.stage((directory / sweepInfoName(options.shard)).string(), sweepInfoJson(*grid, options.shard));
      !staged)
    return badInput(err, staged.error());
  if (auto committed = files.commit(); !committed) return badInput(err, committed.error());

  long long notOk = 0;
  for (const SweepRow& row : result->rows) notOk += row.status != RunStatus::Ok;
  io.out << table << ": " << result->rows.size() << " runs";
  if (notOk > 0) io.out << " (" << notOk << " not ok: see the status column)";
  io.out << "\n";
  return kExitOk;
}

}  // namespace

CommandAction defineSweep(CLI::App& command) {
  auto options = std::make_shared<SweepOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--vary", options->vary,
                     "vary the scene key at POINTER (a JSON pointer: /controller/kp, /arm/links, "
                     "/simulation/dt, …) over SPEC: v1,v2,… or a:b:n (n values, both ends) or "
                     "a:b:n:log; repeat for a grid, the first varying slowest")
      ->option_text("POINTER=SPEC")
      ->allow_extra_args(false);
  command.add_option("--controller", options->controller,
                     "feedforward, pd, open-loop, computed-torque, or all (the four, varying fastest)")
      ->option_text("NAME|all")
      ->default_str("the scene's")
      ->check(oneOf({"feedforward", "pd", "open-loop", "computed-torque", "all"}, "controller"));
  command.add_option("--plant", options->plant, "the simulated arm of every run: rigid or box2d")
      ->option_text("NAME")
      ->default_str("each scene's")
      ->check(oneOf({"rigid", "box2d"}, "plant"));
  command.add_option("--jobs", options->jobs, "local worker threads")
      ->option_text("J")
      ->default_str("the cores")
      ->check(integerBetween(1, 1024));
  command.add_option("--shard", options->shard,
                     "run only shard K of N: the runs r (0-based, grid order) with r mod N = K − 1; "
                     "writes DIR/sweep-K-of-N.csv for sweep-merge")
      ->option_text("K/N");
  command.add_flag("--traces", options->traces, "also write DIR/trace-<run>.csv of every run");
  addProgressOption(command, options->progress);
  command.add_option("--out", options->outDir, "write DIR/sweep.csv (or sweep-K-of-N.csv) and its .json")
      ->option_text("DIR")
      ->required();
  command.footer(
      "Columns: run, one per POINTER, controller, plant, status, steps, max_posture_error, "
      "rms_posture_error, max_tip_error, rms_tip_error, max_abs_torque, spectral_radius, "
      "sim_seconds. Every grid point's scene is validated before anything runs; a diverged or "
      "colliding run is a row with its status. Progress on stderr.");
  return [options](const CommandIo& io) { return runSweepCommand(*options, io); };
}

}  // namespace posturelab::cli
