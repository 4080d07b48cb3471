// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-bench: every benchmark case registers itself in its own file of this folder.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
