# SPDX-License-Identifier: GPL-3.0-or-later
# What a controller drives: the Plant, contact and collision-monitor interfaces, the integrators
# and the rigid plant (the exact dynamics). Below both sim/ (which drives a plant) and world/
# (whose Box2D plant and collision monitor implement these interfaces).
posturelab_engine_library(plant PUBLIC posturelab_dynamics posturelab_model)
