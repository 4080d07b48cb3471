#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Copies a man page with every non-ASCII character (help2man copies the programs' UTF-8: λ, …,
# ≥) written as troff's Unicode escape \[uXXXX] (groff(7); mandoc reads it too), so that the
# page is ASCII and troff prints it without a warning in any locale, LC_ALL=C included:
#   man-ascii.sh IN.1 OUT.1
set -euo pipefail
LC_ALL=C.UTF-8 perl -CSD -pe 's/([^\x00-\x7F])/sprintf("\\[u%04X]", ord($1))/ge' "$1" >"$2.tmp"
mv "$2.tmp" "$2"
