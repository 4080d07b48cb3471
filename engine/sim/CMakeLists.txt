# SPDX-License-Identifier: GPL-3.0-or-later
# One run of a scene under one controller, in named stages (prepare, loop, finish), on a plant
# the caller's factory builds; the stability estimate; the trace. Knows no Box2D (world/).
posturelab_engine_library(sim PUBLIC posturelab_control posturelab_plant)
