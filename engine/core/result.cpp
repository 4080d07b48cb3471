// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/core/result.hpp"

namespace posturelab {

std::string_view toString(FailureKind kind) {
  switch (kind) {
    case FailureKind::InvalidInput: return "invalid input";
    case FailureKind::Memory: return "memory";
    case FailureKind::Io: return "i/o";
    case FailureKind::Cancelled: return "cancelled";
    case FailureKind::Infeasible: return "infeasible";
    case FailureKind::Diverged: return "diverged";
    case FailureKind::Busy: return "busy";
  }
  return "invalid input";
}

}  // namespace posturelab
