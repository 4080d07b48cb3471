# SPDX-License-Identifier: GPL-3.0-or-later
# Plants, integrators, simulation, stability estimate, trace.
posturelab_engine_library(sim PUBLIC posturelab_control PRIVATE posturelab_world)
