// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The output folder of `posturelab-cli run --out DIR` reflects one run: after the new files
/// are in place, the files an earlier run wrote under the same naming scheme and this run did
/// not write (trace-<controller>.csv, torques-<controller>.<format>, errors.<format>, phase-plane.<format> of
/// controllers or formats not run now) are removed, and so are hidden temporaries
/// (.<name>.tmp-<digits>) that an earlier, killed run left. Other files are never touched.

#include <set>
#include <string>
#include <vector>

namespace posturelab::cli {

/// Every file name a run may write into its folder: trace-<c>.csv, summary.json,
/// torques-<c>.<f>, errors.<f>, phase-plane.<f> for every controller c and plot format f.
std::set<std::string> runOutputNames();

/// Removes from `directory` the run-output files not in `written` (names, not paths) and the
/// hidden temporaries of any run-output name. Returns the names removed, sorted; files that
/// cannot be removed are returned in `failed`.
std::vector<std::string> removeStaleRunOutputs(const std::string& directory, const std::set<std::string>& written,
                                               std::vector<std::string>* failed = nullptr);

}  // namespace posturelab::cli
