// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// How fast a loop of spectral radius ρ > 1 makes errors grow, in the user's terms: an error
/// e_k ~ ρ^k doubles after k = ln 2 / ln ρ steps, i.e. in dt·ln 2 / ln ρ of simulated time. A
/// ρ of 1 + 1.8e-8 at dt = 5 ms doubles in ≈ 53 h: "unstable" in the strict sense, harmless
/// over an 8 s run; the views warn in alarm colours only when errors double within the run.

#include <QString>

namespace posturelab::widgets {

/// Simulated time in which errors double, dt·ln 2 / ln ρ [s]; +∞ for ρ ≤ 1 or a non-finite ρ.
double errorDoublingTime(double rho, double dt);

/// True when errors double within `duration` [s] of simulated time at ρ and step dt [s].
bool errorsDoubleWithin(double rho, double dt, double duration);

/// A simulated time for people: "53 h", "2.5 min", "37 s", "4.2 ms" (two significant digits).
QString formatSimulatedTime(double seconds);

}  // namespace posturelab::widgets
