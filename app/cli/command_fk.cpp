#include "app/cli/cli.hpp"

#include <ostream>

namespace posturelab::cli {

int commandFk(const std::vector<std::string>&, std::ostream&, std::ostream& err) {
  err << "posturelab-cli fk: not built yet\n";
  return kExitFailure;
}

}  // namespace posturelab::cli
