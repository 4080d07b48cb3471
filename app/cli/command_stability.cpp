// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli stability: the stability map ρ(Kp, Kv) of a scene's sampled loop at its start
// (engine/sim/stability_map.hpp), per integrator, as DIR/stability.csv.
#include <charconv>
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/stability_plots.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/core/output_lock.hpp"
#include "posturelab/sim/stability_map.hpp"

namespace posturelab::cli {
namespace {

constexpr IntegratorType kAllIntegrators[] = {IntegratorType::Euler, IntegratorType::SemiImplicitEuler,
                                              IntegratorType::Rk4};

struct StabilityOptions {
  std::string scenePath;
  std::string kp;          ///< A:B:N
  std::string kv;          ///< C:D:N
  bool progress = false;   ///< --progress: one updating line on stderr
  bool log = false;        ///< log-spaced axes
  std::string integrator;  ///< a name, "all", or empty: the scene's
  std::string outDir;
  std::string plots;       ///< png,pdf,svg
};

int badInput(std::ostream& err, const std::string& reason) {
  err << "posturelab-cli stability: " << reason << "\n";
  return kExitBadInput;
}

/// "A:B:N" → the axis' values; the message names the option.
Result<std::vector<double>> readAxis(const std::string& text, bool log, const std::string& option) {
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? std::string::npos : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    return fail(option + ": expected FROM:TO:COUNT, got '" + text + "'");
  auto from = parseNumber(text.substr(0, first), option + " FROM");
  if (!from) return from.failure();
  auto to = parseNumber(text.substr(first + 1, second - first - 1), option + " TO");
  if (!to) return to.failure();
  const std::string countText = text.substr(second + 1);
  int count = 0;
  const auto [end, error] = std::from_chars(countText.data(), countText.data() + countText.size(), count);
  if (error != std::errc() || end != countText.data() + countText.size() || countText.empty())
    return fail(option + " COUNT: expected a whole number, got '" + countText + "'");
  return axisValues(GainAxis{*from, *to, count, log}, option);
}

/// 17 significant digits, shortest of fixed and scientific (as the trace CSV).
void appendNumber(std::string& text, double value) {
  char buffer[64];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
  text.append(buffer, written.ptr);
}

int runStability(const StabilityOptions& parsed, const CommandIo& io) {
  auto scene = loadSceneArgument(parsed.scenePath, io.in);
  if (!scene) return badInput(io.err, scene.error());
  auto kp = readAxis(parsed.kp, parsed.log, "--kp");
  if (!kp) return badInput(io.err, kp.error());
  auto kv = readAxis(parsed.kv, parsed.log, "--kv");
  if (!kv) return badInput(io.err, kv.error());
  std::vector<IntegratorType> integrators;
  if (parsed.integrator == "all")
    integrators.assign(std::begin(kAllIntegrators), std::end(kAllIntegrators));
  else if (parsed.integrator.empty())
    integrators.push_back(scene->simulation.integrator);
  else if (auto type = integratorTypeFromString(parsed.integrator))
    integrators.push_back(*type);
  else
    return badInput(io.err, "--integrator: unknown integrator '" + parsed.integrator + "'");

  auto formats = readStabilityPlotFormats(parsed.plots);
  if (!formats) return badInput(io.err, formats.error());

  ProgressLine progress(io.err, "stability", progressWanted(parsed.progress, io.err));
  std::mutex progressMutex;
  RunControl control;
  control.progress = [&](long long done, long long total) {
    const std::lock_guard<std::mutex> lock(progressMutex);
    progress.update(done, total);
  };
  auto maps = computeStabilityMaps(*scene, *kp, *kv, integrators, control);
  if (!maps) return badInput(io.err, maps.error());
  progress.finish();

  std::string csv = "integrator,kp,kv,spectral_radius\n";
  for (const StabilityMap& map : *maps) {
    for (std::size_t i = 0; i < map.kp.size(); ++i) {
      for (std::size_t j = 0; j < map.kv.size(); ++j) {
        csv += toString(map.integrator);
        csv += ',';
        appendNumber(csv, map.kp[i]);
        csv += ',';
        appendNumber(csv, map.kv[j]);
        csv += ',';
        appendNumber(csv, map.at(i, j));
        csv += '\n';
      }
    }
  }
  std::error_code error;
  std::filesystem::create_directories(parsed.outDir, error);
  if (error) return badInput(io.err, "--out: cannot create '" + parsed.outDir + "' (" + error.message() + ")");
  const auto lock = OutputLock::acquire(parsed.outDir, "stability", "posturelab-cli stability");
  if (!lock) {
    io.err << "posturelab-cli stability: " << lock.error() << "\n";
    return exitCodeOf(lock.errorKind());
  }
  StagedFiles files;
  const std::string path = (std::filesystem::path(parsed.outDir) / "stability.csv").string();
  if (auto staged = files.stage(path, csv); !staged) return badInput(io.err, staged.error());
  if (!formats->empty()) {
    if (auto staged = stageStabilityPlots(*maps, *scene, *formats, parsed.log, parsed.outDir, files); !staged)
      return badInput(io.err, staged.error());
  }
  if (auto committed = files.commit(); !committed) return badInput(io.err, committed.error());

  // One line per integrator: where the scene's gains sit and the suggestion.
  for (const StabilityMap& map : *maps) {
    io.out << toString(map.integrator) << ": " << map.kp.size() * map.kv.size() << " points, ";
    std::size_t stable = 0;
    for (double rho : map.rho) stable += classifyStability(rho) == StabilityLabel::Stable;
    io.out << stable << " stable";
    if (const auto& best = map.suggestion)
      io.out << "; largest stable gains for dt = " << scene->simulation.dt << " s: kp " << best->kp << ", kv "
             << best->kv << " (spectral radius " << formatSpectralRadius(best->rho, "-") << "; the edge within "
             << best->kpBracket << " in kp)";
    io.out << "\n";
  }
  return kExitOk;
}

}  // namespace

CommandAction defineStability(CLI::App& command) {
  auto options = std::make_shared<StabilityOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--kp", options->kp, "the Kp axis: COUNT values from FROM to TO inclusive")
      ->option_text("FROM:TO:COUNT")
      ->required();
  command.add_option("--kv", options->kv, "the Kv axis: COUNT values from FROM to TO inclusive")
      ->option_text("FROM:TO:COUNT")
      ->required();
  command.add_flag("--log", options->log, "space both axes evenly in log(gain)");
  addProgressOption(command, options->progress);
  command.add_option("--integrator", options->integrator, "euler, semi-implicit-euler, rk4, or all")
      ->option_text("NAME|all")
      ->default_str("the scene's")
      ->check(oneOf({"euler", "semi-implicit-euler", "rk4", "all"}, "integrator"));
  command.add_option("--out", options->outDir, "write DIR/stability.csv (created if missing)")
      ->option_text("DIR")
      ->required();
  command.add_option("--plots", options->plots,
                     "also a heat map per integrator, DIR/stability-<integrator>.FMT: the rho = 1 "
                     "contour, the scene's gains (circle) and the largest stable gains (diamond)")
      ->option_text("FMT[,FMT…]");
  command.footer(
      "Spectral radius of the scene's sampled loop (its controller, the rigid plant at its dt) at the "
      "start of the path for every Kp × Kv on the grid, uniform over the joints: "
      "integrator,kp,kv,spectral_radius, 17 significant digits, one row per integrator and point. "
      "Below 1 - 1e-9 stable, within 1e-9 of 1 marginal, above unstable.");
  return [options](const CommandIo& io) { return runStability(*options, io); };
}

}  // namespace posturelab::cli
