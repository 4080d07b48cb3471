// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include <CLI/CLI.hpp>

namespace posturelab::cli {

void addProgressOption(CLI::App& command, bool& flag) {
  command.add_flag("--progress", flag,
                   "show progress on stderr, one updating line (by itself when stderr is a terminal)");
}

bool progressWanted(bool requested, const std::ostream& err) {
  if (requested) return true;
  return &err == &std::cerr && ::isatty(STDERR_FILENO) == 1;
}

ProgressLine::ProgressLine(std::ostream& err, std::string phase, bool enabled)
    : err_(err), phase_(std::move(phase)), enabled_(enabled) {}

ProgressLine::~ProgressLine() {
  // a phase that stopped early (an error, a refusal) ends its line where it stood
  if (enabled_ && started_ && !finished_) err_ << '\n' << std::flush;
}

void ProgressLine::update(double fraction) {
  if (!enabled_ || finished_ || !std::isfinite(fraction)) return;
  const int percent = static_cast<int>(std::floor(100.0 * std::clamp(fraction, 0.0, 1.0)));
  if (percent == shown_) return;
  shown_ = percent;
  started_ = true;
  // "\r" returns to the line's start; three places for the number, so nothing is left over
  err_ << '\r' << phase_ << ": " << std::setw(3) << percent << " %" << std::flush;
}

void ProgressLine::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (shown_ != 100) err_ << '\r' << phase_ << ": " << std::setw(3) << 100 << " %";
  err_ << '\n' << std::flush;
}

}  // namespace posturelab::cli
