# SPDX-License-Identifier: GPL-3.0-or-later
# Running a scene: runScene, the one entry point both fronts call. Above sim/ (the stages of
# one run) and world/ (the scene's collision World and the Box2D plant, which it hands to sim
# as the plant factory).
posturelab_engine_library(run PUBLIC posturelab_sim posturelab_world)
