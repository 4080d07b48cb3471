// SPDX-License-Identifier: GPL-3.0-or-later
/// @file
/// The programs that draw and plan themselves (or refuse figures themselves): no hand-over.

#include "app/cli/helper_hand_over.hpp"

namespace posturelab::cli {

std::optional<int> handOverToHelper(const std::vector<std::string>&, std::ostream&) { return std::nullopt; }

}  // namespace posturelab::cli
