# SPDX-License-Identifier: GPL-3.0-or-later
# Batch runs: parameter sweeps (the grid of scene variations, the runner, the sweep table and
# shard merging). Runs scenes through run/, writes through io/.
posturelab_engine_library(batch PUBLIC posturelab_run posturelab_io)
