#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs one libFuzzer target the way CI does:
#   run_fuzzer.sh FUZZER WORKDIR SECONDS RUNS DICT REGRESSIONS SEED_DIR...
# 1. replays every file in REGRESSIONS (inputs that once crashed; each must now pass) and
#    every seed, each whole (no -max_len: libFuzzer would cut a 200 KB depth-100 000 input to
#    its first max_len bytes, which no longer reproduce what it broke),
# 2. fuzzes for at most SECONDS seconds or RUNS inputs, starting from the seed folders and the
#    corpus kept in WORKDIR/corpus from earlier runs, with -max_len the larger of 8192 and the
#    largest seed (so no seed is cut). A crash leaves its input in WORKDIR/artifacts/; copy it
#    into REGRESSIONS so that every later run replays it.
set -euo pipefail
fuzzer=$1 workdir=$2 seconds=$3 runs=$4 dict=$5 regressions=$6
shift 6
seeds=()
for dir in "$@"; do
  if compgen -G "$dir/*" >/dev/null; then seeds+=("$dir"); fi
done

mkdir -p "$workdir/corpus" "$workdir/artifacts"
options=(-dict="$dict" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024
         -artifact_prefix="$workdir/artifacts/" -print_final_stats=1)
# POSTURELAB_FUZZ_SEED (set by CTest): the same inputs on every run; unset or 0: a random seed.
if [ "${POSTURELAB_FUZZ_SEED:-0}" != 0 ]; then options+=(-seed="$POSTURELAB_FUZZ_SEED"); fi

mapfile -t replay < <(find "$regressions" -type f ! -name 'README*' | sort)
mapfile -t seed_files < <(for dir in "${seeds[@]}"; do find "$dir" -type f ! -name 'README*'; done | sort)
if [ ${#replay[@]} -gt 0 ] || [ ${#seed_files[@]} -gt 0 ]; then
  echo "== replaying ${#replay[@]} regression input(s) from $regressions and ${#seed_files[@]} seed(s), each whole"
  "$fuzzer" "${options[@]}" "${replay[@]}" "${seed_files[@]}"
fi

max_len=8192
for file in "${seed_files[@]}"; do
  size=$(stat -c %s "$file")
  if [ "$size" -gt "$max_len" ]; then max_len=$size; fi
done
echo "== fuzzing for at most $seconds s or $runs inputs of at most $max_len bytes from ${seeds[*]:-no seeds}"
status=0
"$fuzzer" "${options[@]}" -max_len="$max_len" -max_total_time="$seconds" -runs="$runs" \
  "$workdir/corpus" "${seeds[@]}" >"$workdir/last-run.log" 2>&1 || status=$?
# libFuzzer's progress lines ("#1234 NEW cov: …") are many; the rest says what happened.
grep -v -e '^#[0-9]' -e '" # Uses: ' "$workdir/last-run.log" || true
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED (exit $status); the crashing input is in $workdir/artifacts/:" >&2
  ls -1 "$workdir/artifacts/" >&2
  exit 1
fi
echo "fuzz: no crash"
