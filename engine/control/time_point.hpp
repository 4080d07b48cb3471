// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// z and its derivatives at one instant, as every time scaling gives them.

namespace posturelab {

/// z and its derivatives at one t.
struct TimePoint {
  double z = 0.0;      ///< path parameter, 0 → 1
  double zdot = 0.0;   ///< ż [1/s]
  double zddot = 0.0;  ///< z̈ [1/s²]
};

}  // namespace posturelab
