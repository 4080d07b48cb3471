# SPDX-License-Identifier: GPL-3.0-or-later
# The Box2D world, the Box2D plant (implements sim/plant.hpp: headers only, no link to
# posturelab_sim, which links this), obstacle geometry, collision checking.
posturelab_engine_library(world PUBLIC posturelab_model posturelab_kinematics PRIVATE box2d::box2d)
