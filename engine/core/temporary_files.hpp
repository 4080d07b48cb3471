// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The temporary files this process has on disk right now (atomic writes stage into hidden
/// siblings of their targets), kept where a signal handler can reach them: an interrupted
/// program (SIGINT, SIGTERM) calls removeTemporaryFiles() from its handler so that no
/// `.name.tmp-…` file outlives it. The engine installs no handler itself (posturelab-cli does).

#include <string>

namespace posturelab {

/// Remembers `path` until forgetTemporaryFile(path). Call before the file is created.
/// At most kMaxTemporaryFiles at once; beyond that a path is not remembered (best effort).
void rememberTemporaryFile(const std::string& path);
/// Forgets `path` (after it was renamed into place or removed).
void forgetTemporaryFile(const std::string& path);
/// Unlinks every remembered temporary. Async-signal-safe: only atomic loads and unlink(2).
void removeTemporaryFiles() noexcept;

/// Temporaries remembered at once.
inline constexpr int kMaxTemporaryFiles = 256;

}  // namespace posturelab
