// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A small, strict reader of `--name value…` command-line arguments for posturelab-cli.
/// Values may be negative numbers ("--x -0.3"), so no value is ever mistaken for an option.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/core/result.hpp"

namespace posturelab::cli {

/// The arguments after the subcommand, split into options and positional words.
class Arguments {
 public:
  /// `valueCounts` maps each accepted option (with its dashes, "--x") to how many values it
  /// takes (0 for a flag). Unknown options, missing values and repeated options fail.
  static Result<Arguments> parse(const std::vector<std::string>& words,
                                 const std::map<std::string, int>& valueCounts);

  bool has(const std::string& option) const { return values_.count(option) > 0; }
  /// The values given to `option` (empty for a flag or an absent option).
  const std::vector<std::string>& values(const std::string& option) const;
  /// The words that are not options or their values, in order.
  const std::vector<std::string>& positional() const { return positional_; }

  /// The one value of `option` as a finite double; fails naming the option.
  Result<double> number(const std::string& option, std::size_t index = 0) const;
  /// The one value of `option` as an integer in [lo, hi]; fails naming the option.
  Result<long long> integer(const std::string& option, long long lo, long long hi) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// An arm of equal links, as the kinematics commands take it.
struct EqualLinkArm {
  int links = 0;            ///< n, 1 … kMaxSceneLinks
  double linkLength = 0.0;  ///< L [m] > 0
};

/// Reads `--links N` and `--link-length L`; fails naming the option.
Result<EqualLinkArm> equalLinkArm(const Arguments& args);

/// Parses a whole string as a finite double ("1e-3", "-0.5"); fails on trailing junk.
Result<double> parseNumber(const std::string& text, const std::string& what);

}  // namespace posturelab::cli
