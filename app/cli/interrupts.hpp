// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// How posturelab-cli ends when it is interrupted or a write hits a limit:
/// - SIGINT, SIGTERM, SIGHUP: every temporary the process has on disk is removed
///   (engine/core/temporary_files.hpp), one line goes to stderr, and the process exits
///   128 + the signal number (130, 143, 129) — the shell's convention;
/// - SIGXFSZ (a write beyond `ulimit -f`) is ignored, so the write fails with EFBIG and the
///   command reports it like any other write error instead of being killed (rc 153).

namespace posturelab::cli {

/// Installs the handlers above; call once at the start of main.
void installInterruptHandlers();

}  // namespace posturelab::cli
