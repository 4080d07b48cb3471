// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Small pieces of XML text shared by the MJCF and URDF writers.

#include <string>
#include <string_view>

namespace posturelab::xml {

/// A double with 17 significant digits (reads back exactly), shortest of fixed/scientific.
std::string number(double value);
/// Text safe inside a double-quoted attribute (& < > " ' escaped).
std::string attribute(std::string_view text);
/// Text safe inside <!-- … -->: "--" and a trailing '-' broken up, line breaks as spaces.
std::string comment(std::string_view text);

}  // namespace posturelab::xml
