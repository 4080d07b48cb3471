// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The --out FILE of a command that writes one file (report, render), checked before any work
/// is done: its extension is one the command writes, and its folder exists and is writable.

#include <string>
#include <variant>
#include <vector>

#include "posturelab/core/result.hpp"

namespace posturelab::cli {

/// The extension of `path` in lower case, without the dot ("" when none).
std::string extensionOf(const std::string& path);

/// Fails (a one-line reason naming --out) when `path`'s extension is none of `extensions`
/// (lower case, without the dot), or its folder is missing, not a folder or not writable.
Result<std::monostate> checkOutputFile(const std::string& path, const std::vector<std::string>& extensions);

}  // namespace posturelab::cli
