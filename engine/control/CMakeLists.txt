# SPDX-License-Identifier: GPL-3.0-or-later
# Desired trajectory, feedforward torque, controllers, time scaling, posture paths.
posturelab_engine_library(control PUBLIC posturelab_model posturelab_kinematics posturelab_dynamics)
