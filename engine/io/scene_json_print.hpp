// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The text of a scene document as scene files are written: 2-space indents, one member or
/// entry a line, but an array of plain values on one line ([0.6, -0.3, 0.5]) so that waypoints
/// and points read as rows; numbers as the shortest text that reads back to the same double.

#include <string>

#include <nlohmann/json.hpp>

namespace posturelab {

/// `value` printed as above, appended to `out`, its nested lines indented by `indent` spaces
/// more than the first; no trailing newline.
void printSceneJson(const nlohmann::ordered_json& value, std::string& out, int indent = 0);

}  // namespace posturelab
