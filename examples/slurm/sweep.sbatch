#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
#SBATCH --job-name=posturelab-sweep
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --output=sweep/slurm-%A_%a.out
# One shard of the sweep per array task (docs/sweeps.md); run from the folder holding scenes/.
posturelab-cli sweep scenes/paper.json --vary /controller/kp=0.5:32:16:log \
    --vary /simulation/dt=0.002,0.005 --controller all --jobs 1 \
    --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out sweep/
