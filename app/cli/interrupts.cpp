// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/interrupts.hpp"

#include <csignal>
#include <cstring>

#include <unistd.h>

#include "posturelab/core/temporary_files.hpp"

namespace posturelab::cli {
namespace {

void writeError(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

extern "C" void onInterrupt(int signal) {
  // Only async-signal-safe calls: unlink(2) inside removeTemporaryFiles, write(2), _exit(2).
  removeTemporaryFiles();
  writeError(signal == SIGINT    ? "posturelab-cli: interrupted (SIGINT); nothing was left half-written\n"
             : signal == SIGTERM ? "posturelab-cli: terminated (SIGTERM); nothing was left half-written\n"
                                 : "posturelab-cli: hung up (SIGHUP); nothing was left half-written\n");
  ::_exit(128 + signal);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, signal);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

}  // namespace posturelab::cli
