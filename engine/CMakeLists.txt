# SPDX-License-Identifier: GPL-3.0-or-later
# The engine: kinematics, dynamics, scenes, simulation, the Box2D world. No Qt, ever.
#
# One small static library per folder (posturelab_<folder>, exported as posturelab::<folder>),
# each linking the folders its headers and sources use; every arrow points down:
#
#   core ← model ← kinematics, dynamics ← control
#   dynamics ← plant (the Plant, contact and collision-monitor interfaces; the rigid plant)
#   control, plant ← sim (one run in stages, the stability estimate, the trace)
#   plant, kinematics ← world (Box2D: the World, the Box2D plant, collision monitor)
#   sim, world ← run (runScene: the one way to run a scene) ← batch (sweeps)
#   sim, world ← io (reading and writing);  control, world ← planning (OMPL)
#
# Only world/ links Box2D and only planning/ links OMPL.
# posturelab_engine (ALIAS posturelab::engine) is all of them; the fronts link that.

# Headers are included as "posturelab/<folder>/<file>.hpp" (cmake/EngineIncludeRoot.cmake); the
# public ones, which `cmake --install` puts under <prefix>/include/posturelab/, are listed in
# public_headers.cmake.
include(${PROJECT_SOURCE_DIR}/cmake/EngineIncludeRoot.cmake)
posturelab_engine_include_root(${CMAKE_CURRENT_SOURCE_DIR} POSTURELAB_ENGINE_INCLUDE_ROOT)

# posturelab_engine_library(<folder> [PUBLIC <dep>...] [PRIVATE <dep>...]): the library of
# engine/<folder>, every .cpp of the folder (and its subfolders, e.g. dynamics/detail/).
function(posturelab_engine_library folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PUBLIC;PRIVATE")
  set(target posturelab_${folder})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(${target} STATIC ${sources})
  add_library(posturelab::${folder} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${POSTURELAB_ENGINE_INCLUDE_ROOT}>
                                              $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC}
                        PRIVATE ${arg_PRIVATE} $<BUILD_INTERFACE:posturelab_warnings>)
  # No fused multiply-add contraction: the same source gives the same numbers on every build
  # (tests/engine/sim/test_golden_trace.cpp checks the paper run's trace bit for bit).
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
  # Eigen's heap guard (Eigen::internal::set_is_malloc_allowed) in the engine's own code, so that
  # a test can forbid Eigen heap allocations over a stretch of engine calls (asserts on, i.e.
  # without NDEBUG: tests/engine/control/test_controller.cpp). It is always allowed otherwise.
  target_compile_definitions(${target} PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${folder})
  set_property(GLOBAL APPEND PROPERTY POSTURELAB_ENGINE_LIBRARIES ${target})
endfunction()

foreach(folder core model kinematics dynamics control plant world sim run io batch planning)
  add_subdirectory(${folder})
endforeach()

add_library(posturelab_engine INTERFACE)
add_library(posturelab::engine ALIAS posturelab_engine)
get_property(_engine_libraries GLOBAL PROPERTY POSTURELAB_ENGINE_LIBRARIES)
target_link_libraries(posturelab_engine INTERFACE ${_engine_libraries})
set_target_properties(posturelab_engine PROPERTIES EXPORT_NAME engine)
