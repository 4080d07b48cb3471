// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/number_text.hpp"

#include <algorithm>
#include <sstream>

namespace posturelab {

std::string formatNumber(double value, int significantDigits) {
  std::ostringstream text;
  text.precision(std::clamp(significantDigits, 1, kExactDigits));
  text << value;
  return text.str();
}

}  // namespace posturelab
