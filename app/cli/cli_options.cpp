// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/cli_options.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <istream>

#include "posturelab/io/scene_json.hpp"
#include "posturelab/sim/run_memory.hpp"

namespace posturelab::cli {
namespace {

/// Standard input read as a scene is refused beyond this size [bytes] (scene files: the same).
constexpr std::size_t kMaxStandardInputBytes = 256u * 1024u * 1024u;

}  // namespace

namespace {

/// Why `text` is not a finite number, without the option's name; empty when it is one.
std::string numberProblem(const std::string& text, double& value) {
  if (text.empty()) return "expected a number, got nothing";
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return "expected a number, got '" + text + "'";
  if (!std::isfinite(value)) return "must be finite, got '" + text + "'";
  return {};
}

}  // namespace

Result<double> parseNumber(const std::string& text, const std::string& what) {
  double value = 0.0;
  if (std::string problem = numberProblem(text, value); !problem.empty()) return fail(what + ": " + problem);
  return value;
}

// A CLI11 validator returns the reason (empty: accepted); CLI11 prefixes the option's name.
// The empty description keeps the value's name in the help as the option gives it.
CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        return numberProblem(text, value);
      },
      "");
}

CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        if (std::string problem = numberProblem(text, value); !problem.empty()) return problem;
        return value > 0.0 ? std::string() : "must be positive, got " + text;
      },
      "");
}

CLI::Validator nonNegativeNumber() {
  return CLI::Validator(
      [](std::string& text) {
        double value = 0.0;
        if (std::string problem = numberProblem(text, value); !problem.empty()) return problem;
        return value >= 0.0 ? std::string() : "must be ≥ 0, got " + text;
      },
      "");
}

CLI::Validator integerBetween(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) {
        errno = 0;
        char* end = nullptr;
        const long long value = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
          return "expected an integer, got '" + text + "'";
        if (value < lo || value > hi)
          return "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + text;
        return std::string();
      },
      "");
}

CLI::Validator numberBetween(double lo, double hi, const std::string& unit) {
  return CLI::Validator(
      [lo, hi, unit](std::string& text) {
        double value = 0.0;
        if (std::string problem = numberProblem(text, value); !problem.empty()) return problem;
        if (value >= lo && value <= hi) return std::string();
        auto shortest = [](double x) {
          char buffer[32];
          return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
        };
        return "must be between " + shortest(lo) + " and " + shortest(hi) + (unit.empty() ? "" : " " + unit) +
               ", got " + text;
      },
      "");
}

CLI::Validator memorySize() {
  return CLI::Validator(
      [](std::string& text) {
        const auto bytes = parseMemorySize(text);
        return bytes ? std::string() : bytes.error();
      },
      "");
}

void addMemoryLimitOption(CLI::App& command, std::string& limit) {
  command.add_option("--memory-limit", limit,
                     "memory a run may use, e.g. 8G, 1.5GiB, 500MB; the run's estimate (its traces) is "
                     "checked against it before anything runs")
      ->option_text("SIZE")
      ->default_str("2G")
      ->check(memorySize());
}

std::uint64_t memoryLimitOf(const std::string& limit) {
  if (limit.empty()) return kDefaultMemoryLimit;
  const auto bytes = parseMemorySize(limit);
  return bytes ? *bytes : kDefaultMemoryLimit;
}

void addControllerOption(CLI::App& command, std::string& name) {
  command.add_option("--controller", name,
                     "feedforward, pd, open-loop, computed-torque, or all (the four in that "
                     "order: open-loop, pd, feedforward, computed-torque)")
      ->option_text("NAME|all")
      ->default_str("the scene's")
      ->check(oneOf({"feedforward", "pd", "open-loop", "computed-torque", "all"}, "controller"));
}

Result<std::vector<ControllerType>> controllersOf(const std::string& name, const Scene& scene) {
  if (name.empty()) return std::vector<ControllerType>{scene.controller.type};
  if (name == "all") return std::vector<ControllerType>(kPaperFigureControllers.begin(), kPaperFigureControllers.end());
  if (auto type = controllerTypeFromString(name)) return std::vector<ControllerType>{*type};
  return fail("--controller: unknown controller '" + name + "' (feedforward, pd, open-loop, computed-torque or all)");
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

CLI::Validator oneOf(std::vector<std::string> names, const std::string& what) {
  return CLI::Validator(
      [names = std::move(names), what](std::string& text) {
        for (const std::string& name : names)
          if (text == name) return std::string();
        return "unknown " + what + " '" + text + "' (" + joinNames(names) + ")";
      },
      "");
}

void addEqualLinkArmOptions(CLI::App& command, EqualLinkArm& arm) {
  command.add_option("--links", arm.links, "number of links n")
      ->option_text("N")
      ->required()
      ->check(integerBetween(1, kMaxSceneLinks));
  command.add_option("--link-length", arm.linkLength, "length of each link L [m], 1e-6 … 1e4")
      ->option_text("L")
      ->required()
      ->check(numberBetween(kMinSceneLength, kMaxSceneExtent, "m"));
}

Result<std::monostate> checkEqualLinkArm(const EqualLinkArm& arm) {
  const double length = arm.links * arm.linkLength;
  if (!(length <= kMaxSceneExtent))
    return fail("--link-length: the arm is " + std::to_string(length) + " m long (" + std::to_string(arm.links) +
                " links), longer than " + std::to_string(static_cast<int>(kMaxSceneExtent)) + " m");
  return std::monostate{};
}

CLI::Option* addSceneArgument(CLI::App& command, std::string& path) {
  return command.add_option("SCENE", path, "scene file (JSON); - reads it from standard input")
      ->required();
}

Result<Scene> loadSceneArgument(const std::string& path, std::istream& in) {
  auto file = loadSceneFileArgument(path, in);
  if (!file) return file.failure();
  return std::move(file->scene);
}

Result<SceneFile> loadSceneFileArgument(const std::string& path, std::istream& in) {
  if (path != "-") return readSceneFile(path);
  const std::string name = "standard input";
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxStandardInputBytes)
      return fail(name + ": more than " + std::to_string(kMaxStandardInputBytes) +
                  " bytes, larger than any scene file");
  }
  if (in.bad()) return fail(name + ": read error");
  auto scene = parseSceneFile(text);
  if (!scene) return fail(name + ": " + scene.error());
  return scene;
}

}  // namespace posturelab::cli
