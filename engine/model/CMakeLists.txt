# SPDX-License-Identifier: GPL-3.0-or-later
# The arm model, the scene (its obstacles, its checks with typed model paths, its edits),
# simulation settings. No file format: that is engine/io.
posturelab_engine_library(model PUBLIC posturelab_core)
