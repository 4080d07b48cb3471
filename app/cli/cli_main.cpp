// SPDX-License-Identifier: GPL-3.0-or-later
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/interrupts.hpp"

int main(int argc, char** argv) {
  posturelab::cli::installInterruptHandlers();
  std::vector<std::string> args(argv + 1, argv + argc);
  int code = posturelab::cli::kExitFailure;
  try {
    code = posturelab::cli::runCli(args, std::cout, std::cerr);
  } catch (const std::bad_alloc&) {
    // The memory budget (--memory-limit) is checked up front; this is the machine running
    // out below it. One line and exit 1, never an abort.
    std::cerr << "posturelab-cli: out of memory (the machine has less free memory than the run needs; "
                 "try a smaller --memory-limit to see the estimate, a larger dt or fewer links)\n";
    return posturelab::cli::kExitFailure;
  }
  // Output that did not reach stdout (a full disk, /dev/full, a closed descriptor) is a failure.
  errno = 0;
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int error = errno;
    std::cerr << "posturelab-cli: cannot write to standard output (" << (error ? std::strerror(error) : "write error")
              << ")\n";
    return code == posturelab::cli::kExitOk ? posturelab::cli::kExitFailure : code;
  }
  return code;
}
