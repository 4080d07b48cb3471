// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The tip path file of `posturelab-cli track-tip`: a header `x,y`, then one tip position
/// [m] per row, in order, at least two rows.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// Parses the CSV text: header `x,y` (spaces around the names allowed), then ≥ 2 rows of two
/// finite numbers. Blank lines, `\r\n` line ends and a UTF-8 byte-order mark are accepted. The
/// message names the line (1-based) and what is wrong.
Result<std::vector<Eigen::Vector2d>> parseTipPathCsv(const std::string& text);

/// Reads and parses the file at `path`; the message starts with the path.
Result<std::vector<Eigen::Vector2d>> loadTipPathCsv(const std::string& path);

}  // namespace posturelab
