// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Progress of a long command phase on stderr (never stdout): one line that updates in place,
/// "run:  37 %" — rewritten with a carriage return whenever the whole percentage changes — and
/// ends with "100 %" and a newline. Shown with --progress, or by itself when stderr is a
/// terminal; nothing at all otherwise, so scripts and logs see only their usual lines.

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace posturelab::cli {

/// Adds `--progress` to a command (bound to `flag`).
void addProgressOption(CLI::App& command, bool& flag);

/// True if progress is to be shown on `err`: `requested` (--progress), or `err` is the
/// process's std::cerr and file descriptor 2 is a terminal.
bool progressWanted(bool requested, const std::ostream& err);

class ProgressLine {
 public:
  /// `phase`: what runs ("run", "plan", "stability", "sweep"); `enabled` false: prints nothing.
  ProgressLine(std::ostream& err, std::string phase, bool enabled);
  /// A line started but not finished (the phase failed) ends with a newline where it stood.
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// `fraction` of the phase done, clamped to [0, 1]; non-finite values are ignored. Prints only
  /// when the whole percentage changes.
  void update(double fraction);
  /// done of total (total ≤ 0 ignored).
  void update(long long done, long long total) {
    if (total > 0) update(static_cast<double>(done) / static_cast<double>(total));
  }
  /// The phase succeeded: prints 100 % and the newline, once.
  void finish();

 private:
  std::ostream& err_;
  std::string phase_;
  bool enabled_;
  bool started_ = false;
  bool finished_ = false;
  int shown_ = -1;  ///< the percentage on the line, −1: none yet
};

}  // namespace posturelab::cli
