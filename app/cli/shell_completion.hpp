// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Bash and zsh completion scripts written from a program's own CLI11 definition, so that
/// every subcommand and option is completed as soon as it exists. The build writes them with
/// `posturelab-cli --completion bash|zsh` and `posturelab --completion bash|zsh`; the package
/// installs them (bash-completion's completions/ folder, zsh's vendor-completions/).
///
/// Completed: subcommand names, each command's options, file names for positionals and for
/// values named like files (FILE, SCENE, .png, .csv, .json), folders for DIR values; nothing
/// for numbers.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace posturelab::cli {

/// The shells a completion script can be written for.
enum class Shell { Bash, Zsh };

/// "bash" → Shell::Bash, "zsh" → Shell::Zsh, anything else: nothing.
std::optional<Shell> shellFromName(const std::string& name);

/// The completion script of `app` (its subcommands, if it has any) for the executable `program`.
std::string completionScript(const CLI::App& app, const std::string& program, Shell shell);

}  // namespace posturelab::cli
