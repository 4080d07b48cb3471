# SPDX-License-Identifier: GPL-3.0-or-later
# The Box2D world, the Box2D plant (implements plant/plant.hpp), obstacle geometry, collision
# checking (implements plant/collision_monitor.hpp). The only user of Box2D.
posturelab_engine_library(world PUBLIC posturelab_model posturelab_kinematics posturelab_plant PRIVATE box2d::box2d)
