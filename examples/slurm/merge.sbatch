#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#SBATCH --job-name=posturelab-merge
#SBATCH --output=sweep/slurm-merge-%j.out
# After every shard of sweep.sbatch: sweep/sweep.csv from the shards' tables.
posturelab-cli sweep-merge sweep/
