// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// One axis of a parameter sweep as the command line writes it: `POINTER=SPEC`, where POINTER
/// is a JSON pointer (RFC 6901) into the scene file ("/controller/kp", "/arm/links") and SPEC
/// lists the values it takes:
///   - `v1,v2,…`     the values as given: numbers, `true`/`false`, or names ("rk4");
///   - `a:b:n`       n numbers from a to b, both ends included, equally spaced:
///                   v_k = a + (b − a)·k/(n − 1), v_{n−1} = b exactly;
///   - `a:b:n:log`   n numbers from a to b equally spaced in log: v_k = a·(b/a)^{k/(n−1)}, a, b > 0.
/// A number that is an integer (|v| < 2⁵³) is written to the scene as a JSON integer, so that
/// integer keys (`/arm/links`, `/simulation/substeps`) accept it.

#include <string>
#include <vector>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// One value of an axis.
struct SweepValue {
  std::string json;   ///< the value as JSON text, as it is put into the scene ("4", "0.5", "\"rk4\"")
  std::string label;  ///< the value as the sweep table prints it (numbers round-trip exact, names bare)
  bool operator==(const SweepValue&) const = default;
};

/// One `--vary` axis.
struct SweepAxis {
  std::string pointer;              ///< JSON pointer into the scene file, e.g. "/controller/kp"
  std::vector<SweepValue> values;   ///< ≥ 1, in the order given
  bool operator==(const SweepAxis&) const = default;
};

/// Most values one axis may list (a:b:n with n above this is refused).
inline constexpr int kMaxSweepAxisValues = 100000;

/// Parses `POINTER=SPEC`; fails with one line naming what is wrong
/// ("/controller/kp=1:8: expected a:b:n or a:b:n:log").
Result<SweepAxis> parseSweepAxis(const std::string& text);
/// Parses SPEC alone for `pointer` (the Python module passes them apart).
Result<SweepAxis> parseSweepAxis(const std::string& pointer, const std::string& spec);
/// An axis of explicit numbers (the Python module's lists).
Result<SweepAxis> sweepAxisOfNumbers(const std::string& pointer, const std::vector<double>& values);

/// The shortest text that reads back as exactly `value` ("1.4666666666666666", "4", "1e-05").
std::string shortestNumberText(double value);

}  // namespace posturelab
