// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Building blocks for posturelab-cli's subcommands on CLI11: value checks that give one-line
/// reasons naming the option ("--links: must be between 1 and 100000, got 0"), the equal-link
/// arm of the kinematics commands, and the SCENE argument (a file, or "-" for standard input).
///
/// Values may be negative numbers ("--x -0.3", "--posture 1 -2 0.3"): an option's values are
/// taken whatever they look like. "--opt=value" works as well as "--opt value".

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "posturelab/core/result.hpp"
#include "posturelab/io/scene_file.hpp"
#include "posturelab/model/scene.hpp"

namespace posturelab::cli {

/// A finite number ("1e-3", "-0.5"); refuses "nan", "inf", "1.5x" and the empty string.
CLI::Validator finiteNumber();
/// A finite number > 0.
CLI::Validator positiveNumber();
/// A finite number ≥ 0.
CLI::Validator nonNegativeNumber();
/// A finite number in [lo, hi]; the reason names the range and `unit`.
CLI::Validator numberBetween(double lo, double hi, const std::string& unit);
/// A memory size as parseMemorySize reads it ("2G", "1.5GiB", "500MB").
CLI::Validator memorySize();
/// Adds `--memory-limit SIZE` (default 2 GiB, engine/sim/run_memory.hpp) bound to `limit`.
void addMemoryLimitOption(CLI::App& command, std::string& limit);
/// The limit given (already checked by memorySize), or kDefaultMemoryLimit when empty [bytes].
std::uint64_t memoryLimitOf(const std::string& limit);
/// A whole number in [lo, hi].
CLI::Validator integerBetween(long long lo, long long hi);
/// One of `names`; the reason lists them ("unknown plant 'water' (rigid, box2d)").
/// `what` names the kind of value ("plant").
CLI::Validator oneOf(std::vector<std::string> names, const std::string& what);

/// "a, b, c" (for help texts and messages).
std::string joinNames(const std::vector<std::string>& names);

/// Parses a whole string as a finite double ("1e-3", "-0.5"); fails naming `what` on
/// trailing junk, an empty string or a value that is not finite.
Result<double> parseNumber(const std::string& text, const std::string& what);

/// An arm of equal links, as the kinematics commands take it.
struct EqualLinkArm {
  int links = 0;            ///< n, 1 … kMaxSceneLinks
  double linkLength = 0.0;  ///< L [m] > 0
};

/// The whole arm n·L within kMaxSceneExtent; fails naming --link-length.
Result<std::monostate> checkEqualLinkArm(const EqualLinkArm& arm);
/// Adds the required `--links N` and `--link-length L` to `command`, bound to `arm`.
void addEqualLinkArmOptions(CLI::App& command, EqualLinkArm& arm);

/// Adds `--controller NAME|all` (default: the scene's) bound to `name`.
void addControllerOption(CLI::App& command, std::string& name);
/// The controllers `--controller` names: the scene's own when empty, the four of the paper's
/// figures for "all" (kPaperFigureControllers), or one; fails naming the option.
Result<std::vector<ControllerType>> controllersOf(const std::string& name, const Scene& scene);

/// Adds the required positional SCENE (a scene file, or "-" for standard input) bound to `path`.
CLI::Option* addSceneArgument(CLI::App& command, std::string& path);

/// Loads the SCENE argument: the file at `path`, or for "-" the text read from `in` (messages
/// then name "standard input"). Fails with the loader's one-line message.
Result<Scene> loadSceneArgument(const std::string& path, std::istream& in);
/// Same, with the unknown keys of the file, for commands that write the scene back out.
Result<SceneFile> loadSceneFileArgument(const std::string& path, std::istream& in);

}  // namespace posturelab::cli
