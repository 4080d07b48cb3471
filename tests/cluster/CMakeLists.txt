# SPDX-License-Identifier: GPL-3.0-or-later
# Slurm for real (label cluster): a one-node Slurm started by the test in a scratch folder runs
# the job array of docs/sweeps.md (examples/slurm/) and its dependent merge; the merged table must
# equal the unsharded sweep. Needs munge, slurmctld, slurmd and slurm-client
# (packaging/install-deps.sh); without them, or when slurmd cannot run here, it fails saying why.
add_test(NAME slurm_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_sweep.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES LABELS cluster TIMEOUT 600 RUN_SERIAL ON)
