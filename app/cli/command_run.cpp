// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli run: simulates a scene under one or all controllers.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/run_output_folder.hpp"
#include "app/cli/run_plots.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/core/output_lock.hpp"
#include "posturelab/io/run_summary_json.hpp"
#include "posturelab/io/scene_json.hpp"
#include "posturelab/io/trace_csv.hpp"
#include "posturelab/sim/discarding_trace_sink.hpp"
#include "posturelab/sim/run_memory.hpp"
#include "posturelab/sim/scene_timing.hpp"
#include "posturelab/run/run_scene.hpp"

namespace posturelab::cli {
namespace {

struct RunOptions {
  std::string scenePath;
  std::string controller;  ///< a controller name, "all", or empty: the scene's own
  std::string plant;       ///< a plant name, or empty: the scene's own
  std::string outDir;      ///< empty: print the table only
  RunPlotArguments plots;
  bool json = false;       ///< print the summary document instead of the table
  bool quiet = false;      ///< neither table nor notes; only reasons for a failed run
  int every = 0;           ///< write trace rows k = 0, K, 2K, … (0: not given)
  double traceDt = 0.0;    ///< write one trace row every S seconds (0: not given)
  std::string memoryLimit;  ///< empty: the default budget
  bool progress = false;   ///< --progress: one updating line on stderr
};

/// Traces above this size get a note before they are written [bytes].
constexpr double kLargeTraceBytes = 100e6;
/// Characters of one trace value in the CSV, about (shortest round-trip decimals).
constexpr double kTraceValueBytes = 20.0;

/// Trace rows k with k mod K = 0 are written: K from --every or --trace-dt (a whole number
/// of the scene's steps dt), 1 without either. Fails naming the option.
Result<int> traceStride(const RunOptions& options, double dt) {
  if (options.every > 0) return options.every;
  if (options.traceDt <= 0.0) return 1;
  const double steps = options.traceDt / dt;
  const double whole = std::round(steps);
  if (whole < 1.0 || std::abs(steps - whole) > 1e-9 * whole)
    return fail("--trace-dt: " + CLI::detail::to_string(options.traceDt) +
                " s is not a whole number of the scene's steps (dt = " + CLI::detail::to_string(dt) + " s)");
  if (whole > 2e9) return fail("--trace-dt: longer than any run");
  return static_cast<int>(whole);
}

int badInput(std::ostream& err, const std::string& reason) {
  err << "posturelab-cli run: " << reason << "\n";
  return kExitBadInput;
}

std::string formatNumber(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

void printTable(std::ostream& out, const std::vector<SimulationRun>& runs) {
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %-9s %14s %14s %12s %12s %10s %9s\n", "controller",
                "status", "max posture", "rms posture", "max tip", "max |tau|", "spectral", "sim");
  out << line;
  std::snprintf(line, sizeof line, "%-16s %-9s %14s %14s %12s %12s %10s %9s\n", "", "", "[rad]",
                "[rad]", "[m]", "[N·m]", "radius", "[ms]");
  out << line;
  for (const SimulationRun& run : runs) {
    const std::string radius =
        run.spectralRadius ? formatNumber("%.6f", *run.spectralRadius) : std::string("-");
    std::snprintf(line, sizeof line, "%-16s %-9s %14.6e %14.6e %12.4e %12.4e %10s %9.3f\n",
                  std::string(toString(run.controller)).c_str(),
                  std::string(toString(run.outcome.status)).c_str(), run.summary.maxPostureError,
                  run.summary.rmsPostureError, run.summary.maxTipError, run.summary.maxAbsTorque,
                  radius.c_str(), run.simSeconds * 1e3);
    out << line;
  }
}

/// The stability notes of the runs, one line each (standard error: notes never go to stdout).
void printNotes(std::ostream& err, const std::vector<SimulationRun>& runs) {
  for (const SimulationRun& run : runs) {
    if (!run.stabilityNote.empty())
      err << "posturelab-cli run: note (" << toString(run.controller) << "): " << run.stabilityNote << "\n";
    if (!run.pathStabilityNote.empty())
      err << "posturelab-cli run: note (" << toString(run.controller) << "): " << run.pathStabilityNote << "\n";
  }
}

int runScene(const RunOptions& parsed, const CommandIo& io) {
  std::ostream& out = io.out;
  std::ostream& err = io.err;
  const std::string& scenePath = parsed.scenePath;
  auto scene = loadSceneArgument(scenePath, io.in);
  if (!scene) return badInput(err, scene.error());

  auto plots = readRunPlotRequest(parsed.plots, static_cast<int>(scene->linkLengths().size()));
  if (!plots) return badInput(err, plots.error());
  if (*plots && parsed.outDir.empty())
    return badInput(err, "--plots needs --out DIR (the figures are written beside the traces)");
  if ((parsed.every > 0 || parsed.traceDt > 0.0) && parsed.outDir.empty())
    return badInput(err, std::string(parsed.every > 0 ? "--every" : "--trace-dt") +
                             " needs --out DIR (it thins the trace files)");
  const auto stride = traceStride(parsed, scene->simulation.dt);
  if (!stride) return badInput(err, stride.error());

  const auto chosen = controllersOf(parsed.controller, *scene);
  if (!chosen) return badInput(err, chosen.error());
  const std::vector<ControllerType>& controllers = *chosen;

  // With --out and without --plots the traces stream into their files as the runs make them
  // (memory: one block of rows per run, whatever the number of steps); otherwise every run's
  // trace is kept until the end (table, summary, plots). Refuse up front what cannot be held,
  // with the estimate, before anything is allocated.
  const bool stream = !parsed.outDir.empty() && !*plots;
  const int runCount = static_cast<int>(controllers.size());
  const std::uint64_t memoryLimit = memoryLimitOf(parsed.memoryLimit);
  if (auto fits = checkRunMemory(estimateRunMemory(*scene, runCount, stream ? TraceStorage::Streamed : TraceStorage::Memory),
                                 memoryLimit);
      !fits) {
    std::string reason = (scenePath == "-" ? std::string("standard input") : scenePath) + ": " + fits.error();
    const RunMemoryEstimate streamed = estimateRunMemory(*scene, runCount, TraceStorage::Streamed);
    if (!stream && streamed.total() <= memoryLimit)
      reason += "; with --out DIR (and no --plots) the traces stream to their files and the run needs ≈ " +
                formatBytes(streamed.total());
    return badInput(err, reason);
  }

  RunSceneOptions options;
  options.memoryLimit = memoryLimit;
  // --quiet keeps a terminal clean unless --progress asks for the line
  ProgressLine progress(err, "run", parsed.progress || (!parsed.quiet && progressWanted(false, err)));
  options.control.progress = [&progress](long long done, long long total) { progress.update(done, total); };
  if (!parsed.plant.empty()) {
    const std::string& name = parsed.plant;
    const auto type = plantTypeFromString(name);
    if (!type) return badInput(err, "--plant: unknown plant '" + name + "' (rigid or box2d)");
    options.plantType = *type;
  }
  const std::string& directory = parsed.outDir;
  // One writer of the folder's run set at a time (engine/core/output_lock.hpp), from the
  // folder's creation to the last stale file removed. Declared before madeFolder, so that the
  // lock is still held while a failed run's folder is taken away.
  std::optional<OutputLock> lock;
  // A streamed run writes into the folder while it runs: make it now, and take it away again
  // (when this run made it and nothing but its lock file is in it) if the run fails.
  struct MadeFolder {
    std::string path, lockFile;
    ~MadeFolder() {
      if (path.empty()) return;
      std::error_code ignored;
      for (const auto& entry : std::filesystem::directory_iterator(path, ignored))
        if (entry.path().string() != lockFile) return;
      std::filesystem::remove(lockFile, ignored);
      std::filesystem::remove(path, ignored);
    }
  } madeFolder;
  auto makeFolder = [&]() -> Result<std::monostate> {
    std::error_code error;
    const bool existed = std::filesystem::exists(directory, error);
    std::filesystem::create_directories(directory, error);
    if (error) return fail("--out: cannot create '" + directory + "' (" + error.message() + ")");
    auto locked = OutputLock::acquire(directory, "run", "posturelab-cli run");
    if (!locked) return locked.failure();
    lock.emplace(std::move(locked).value());
    if (!existed && stream) {
      madeFolder.path = directory;
      madeFolder.lockFile = lock->path();
    }
    return std::monostate{};
  };
  // Bad input exits 2, a folder another run is writing 1 (exitCodeOf).
  const auto refuse = [&err](const Failure& failure) {
    err << "posturelab-cli run: " << failure.message << "\n";
    return static_cast<int>(exitCodeOf(failure.kind));
  };
  if (stream)
    if (auto made = makeFolder(); !made) return refuse(made.failure());
  if (!directory.empty()) {
    if (!parsed.quiet) {
      // N + 1 rows a complete run writes, thinned by the stride; 16 + 7n + 3 columns.
      const Trace shape(static_cast<int>(scene->linkLengths().size()), 0);
      const double rows = std::floor(static_cast<double>(controlSteps(*scene)) / *stride) + 1.0;
      const double bytes = kTraceValueBytes * rows * shape.columns() * runCount;
      if (bytes > kLargeTraceBytes) {
        char size[32];
        std::snprintf(size, sizeof size, bytes >= 1e9 ? "%.1f GB" : "%.0f MB", bytes >= 1e9 ? bytes / 1e9 : bytes / 1e6);
        err << "posturelab-cli run: note: writing about " << size << " of traces to " << directory
            << " (" << static_cast<long long>(rows) << " rows of " << shape.columns()
            << " columns each); --every K or --trace-dt S writes one row in K\n";
      }
    }
  }
  auto traceName = [](ControllerType controller) { return "trace-" + std::string(toString(controller)) + ".csv"; };
  auto tracePath = [&](ControllerType controller) {
    return (std::filesystem::path(directory) / traceName(controller)).string();
  };

  // Every row's `collision` column comes from the actual arm against the scene's obstacles;
  // a run that touches one ends with status collision (first time, link and obstacle).
  StagedFiles files;  // every file is staged first, then all are moved into place together
  std::optional<Result<SceneRuns>> ran;
  if (stream) {
    // Each trace's temporary is open while the runs go: stage k's writer opens stage k + 1,
    // the innermost runs the scene, whose c-th run writes through writers[c].
    const int links = static_cast<int>(scene->linkLengths().size());
    std::vector<std::unique_ptr<TraceCsvWriter>> writers(controllers.size());
    options.traceSink = [&writers](std::size_t c) -> TraceSink* { return writers[c].get(); };
    std::string stageError;
    std::function<void(std::size_t)> stageFrom = [&](std::size_t c) {
      if (c == controllers.size()) {
        ran = posturelab::runScene(*scene, controllers, options);
        return;
      }
      const auto staged = files.stage(tracePath(controllers[c]), [&](std::ostream& file) {
        writers[c] = std::make_unique<TraceCsvWriter>(file, links, *stride, scene->arm.torqueLimit.has_value());
        stageFrom(c + 1);
        writers[c].reset();  // writes out what it buffered, before the stream is checked
      });
      if (!staged && stageError.empty()) stageError = staged.error();
    };
    stageFrom(0);
    if (!stageError.empty()) return badInput(err, stageError);
  } else {
    // Without --out nothing reads a trace (the table and --json print summaries): one run
    // streams into a sink that keeps no rows (engine/sim/discarding_trace_sink.hpp), the same
    // summary without allocating and zeroing all N + 1 rows. Several runs keep their traces,
    // which lets them run side by side (streamed runs go one after another).
    DiscardingTraceSink discard;
    if (directory.empty() && controllers.size() == 1)
      options.traceSink = [&discard](std::size_t) -> TraceSink* { return &discard; };
    ran = posturelab::runScene(*scene, controllers, options);
  }
  if (!*ran) return badInput(err, ran->error());
  progress.finish();
  if (!(*ran)->failures.empty()) return badInput(err, (*ran)->failures.front().reason);
  const std::vector<SimulationRun>& runs = (*ran)->runs;

  if (!directory.empty()) {
    if (!stream)
      if (auto made = makeFolder(); !made) return refuse(made.failure());
    std::set<std::string> written{"summary.json"};
    std::vector<const SimulationRun*> pointers;
    for (const SimulationRun& run : runs) {
      if (!stream) {
        // Streamed into the temporary: no second copy of the trace as text in memory.
        const int every = *stride;
        if (auto staged = files.stage(tracePath(run.controller),
                                      [&run, every](std::ostream& file) { streamTraceCsv(run.trace, file, every); });
            !staged)
          return badInput(err, staged.error());
      }
      written.insert(traceName(run.controller));
      pointers.push_back(&run);
    }
    // A time-optimal scene's plots add its phase plane (the retiming once more, with it).
    std::optional<TimeOptimalTiming> retimed;
    if (*plots && scene->timing.profile == TimingProfile::TimeOptimal) {
      auto timed = retimeScene(*scene, kDefaultRetimeGrid, std::nullopt, RetimeDetail::WithPhasePlane);
      if (!timed) return badInput(err, timed.error());
      retimed = std::move(timed).value();
    }
    for (const std::string& extension : *plots ? plotFileSuffixes(**plots) : std::vector<std::string>{}) {
      written.insert("errors." + extension);
      if (retimed) written.insert("phase-plane." + extension);
      for (const SimulationRun& run : runs) written.insert("torques-" + std::string(toString(run.controller)) + "." + extension);
    }
    const std::string summaryPath = (std::filesystem::path(directory) / "summary.json").string();
    if (auto staged = files.stage(summaryPath, runSummaryToJson(scenePath, scene->name, pointers));
        !staged)
      return badInput(err, staged.error());
    if (*plots) {
      if (auto staged =
              stageRunPlots(**plots, runs, *scene, directory, files, retimed ? &*retimed : nullptr);
          !staged)
        return badInput(err, staged.error());
    }
    if (auto committed = files.commit(); !committed) return badInput(err, committed.error());
    madeFolder.path.clear();
    // The folder reflects this run: files of an earlier run under our names go.
    std::vector<std::string> failed;
    const auto removed = removeStaleRunOutputs(directory, written, &failed);
    if (!removed.empty()) {
      err << "posturelab-cli run: removed files of an earlier run:";
      for (std::size_t k = 0; k < removed.size(); ++k) err << (k ? ", " : " ") << removed[k];
      err << "\n";
    }
    if (!failed.empty()) {
      err << "posturelab-cli run: could not remove files of an earlier run:";
      for (std::size_t k = 0; k < failed.size(); ++k) err << (k ? ", " : " ") << failed[k];
      err << "\n";
    }
  }

  if (parsed.json) {
    std::vector<const SimulationRun*> pointers;
    for (const SimulationRun& run : runs) pointers.push_back(&run);
    out << runSummaryToJson(scenePath, scene->name, pointers);
  } else if (!parsed.quiet) {
    printTable(out, runs);
  }
  if (!parsed.quiet) printNotes(err, runs);
  // A collision is a result (the status column and summary.json say so, one line here);
  // a run that diverged or was cancelled did not finish, and the exit status says that.
  int code = kExitOk;
  for (const SimulationRun& run : runs) {
    if (run.outcome.status == RunStatus::Ok) continue;
    if (run.outcome.status == RunStatus::Collision && parsed.quiet) continue;
    err << "posturelab-cli run: " << toString(run.controller) << ": " << run.outcome.message;
    if (!run.outcome.hint.empty()) err << "; " << run.outcome.hint;
    err << "\n";
    if (run.outcome.status != RunStatus::Collision) code = kExitFailure;
  }
  return code;
}

}  // namespace

CommandAction defineRun(CLI::App& command) {
  auto options = std::make_shared<RunOptions>();
  addSceneArgument(command, options->scenePath);
  addControllerOption(command, options->controller);
  command.add_option("--plant", options->plant, "the simulated arm: rigid (exact dynamics) or box2d")
      ->option_text("NAME")
      ->default_str("the scene's")
      ->check(oneOf({"rigid", "box2d"}, "plant"));
  command.add_option("--out", options->outDir,
                     "write DIR/trace-<controller>.csv and DIR/summary.json (created if missing; "
                     "all files or none)")
      ->option_text("DIR");
  CLI::Option* every =
      command.add_option("--every", options->every, "write one trace row in K (rows k = 0, K, 2K, …)")
          ->option_text("K")
          ->default_str("1")
          ->check(integerBetween(1, 2000000000));
  command.add_option("--trace-dt", options->traceDt,
                     "write one trace row every S seconds, a whole number of the scene's dt")
      ->option_text("S")
      ->check(positiveNumber())
      ->excludes(every);
  command.add_flag("--json", options->json,
                   "print the summary (the document of DIR/summary.json) instead of the table");
  command.add_flag("--quiet", options->quiet,
                   "print neither the table nor notes; only a failed run's reason (stderr)");
  addRunPlotOptions(command, options->plots);
  addMemoryLimitOption(command, options->memoryLimit);
  addProgressOption(command, options->progress);
  command.footer(
      "Prints one row per controller: status, max and rms posture error, max tip error, max "
      "|tau|, spectral radius, simulation time; notes go to stderr. A collision is reported as "
      "a status; exit 1 if a run diverged.");
  return [options](const CommandIo& io) { return runScene(*options, io); };
}

}  // namespace posturelab::cli
