# SPDX-License-Identifier: GPL-3.0-or-later
# The arm model, the scene and its obstacles, simulation settings.
posturelab_engine_library(model PUBLIC posturelab_core)
