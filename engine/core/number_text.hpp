// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Numbers in messages: one formatter, so that every message the engine and its fronts give
/// writes the same value the same way (beside engine/core/message_text.hpp, which makes a
/// user's text safe for a message).

#include <string>

namespace posturelab {

/// Significant digits of a number in a message (what a person compares) [-].
inline constexpr int kMessageDigits = 6;
/// Significant digits that give back the same double when read (a value quoted exactly) [-].
inline constexpr int kExactDigits = 17;

/// `value` in the shortest of fixed or scientific notation with at most `significantDigits`
/// significant digits, trailing zeros dropped (as printf's %g): 0.005 → "0.005",
/// 1e-05 → "1e-05", 1234567 → "1.23457e+06"; "inf", "-inf", "nan" for those.
std::string formatNumber(double value, int significantDigits = kMessageDigits);

}  // namespace posturelab
