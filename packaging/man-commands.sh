#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the [COMMANDS] section of posturelab-cli(1) for help2man --include: every command of
#   man-commands.sh POSTURELAB-CLI > commands.h2m
# listed by `posturelab-cli --help`, with its own help (`posturelab-cli help COMMAND`) as
# preformatted text.
set -euo pipefail
cli=$1
roff() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/" -e 's/-/\\-/g'; }
echo "[COMMANDS]"
"$cli" --help | sed -n '/^Commands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p' | while read -r command; do
  echo ".SS $command"
  echo ".nf"
  "$cli" help "$command" | roff
  echo ".fi"
done
