# SPDX-License-Identifier: GPL-3.0-or-later
# The engine: kinematics, dynamics, scenes, simulation, the Box2D world. No Qt, ever.
file(GLOB_RECURSE POSTURELAB_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(posturelab_engine STATIC ${POSTURELAB_ENGINE_SOURCES})
target_include_directories(posturelab_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(posturelab_engine
  PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE box2d::box2d ${OMPL_LIBRARIES} posturelab_warnings)
# OMPL (the posture planner) is private to the engine; its headers are system headers.
target_include_directories(posturelab_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
set_target_properties(posturelab_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
