#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The sweep as a Slurm job array and its merge as a job that waits for every task to succeed.
set -euo pipefail
here=$(dirname "$0")
mkdir -p sweep
array=$(sbatch --parsable "$here/sweep.sbatch")
merge=$(sbatch --parsable --dependency="afterok:${array%%;*}" "$here/merge.sbatch")
echo "array job ${array%%;*} writes sweep/sweep-K-of-4.csv, merge job ${merge%%;*} sweep/sweep.csv"
