# SPDX-License-Identifier: GPL-3.0-or-later
# The posture planner (OMPL, private; its headers are system headers) and the obstacle map.
posturelab_engine_library(planning PUBLIC posturelab_control posturelab_world Threads::Threads
                          PRIVATE ${OMPL_LIBRARIES})
target_include_directories(posturelab_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
