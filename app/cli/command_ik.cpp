#include "app/cli/cli.hpp"

#include <ostream>

namespace posturelab::cli {

int commandIk(const std::vector<std::string>&, std::ostream&, std::ostream& err) {
  err << "posturelab-cli ik: not built yet\n";
  return kExitFailure;
}

}  // namespace posturelab::cli
