# SPDX-License-Identifier: GPL-3.0-or-later
# Every tests/test_*.cpp is one QTest executable registered with CTest, run headless.
find_package(mujoco REQUIRED)
find_package(benchmark REQUIRED)

option(POSTURELAB_BUILD_PACKAGING_TESTS
       "Test the Debian package built from this tree (tests/packaging)" ON)

# What every test executable is compiled and linked with; test_gui_* also link the GUI library.
# The precompiled-header owners below get the same, so that their PCH fits every test.
function(posturelab_test_usage target gui)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE posturelab_engine posturelab_cli_lib Qt6::Test
                        mujoco::mujoco posturelab_warnings)
  if(gui)
    target_link_libraries(${target} PRIVATE posturelab_gui_lib)
    target_compile_definitions(${target} PRIVATE POSTURELAB_GUI_PATH="$<TARGET_FILE:posturelab>")
  endif()
  target_compile_definitions(${target} PRIVATE
    POSTURELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    POSTURELAB_CLI_PATH="$<TARGET_FILE:posturelab-cli>")
endfunction()

# One PCH for the non-GUI tests and one for the GUI tests (QtTest itself differs with
# QT_WIDGETS_LIB), each owned by an object library of one empty source, so that no test waits
# for another test to be built.
set(_test_pch ${POSTURELAB_PCH_STANDARD} ${POSTURELAB_PCH_EIGEN} <QtTest> <atomic> <random>)
set(_gui_test_pch ${_test_pch} <QtWidgets> <qcustomplot.h>)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pch_owner.cpp
     CONTENT "// Owner of a precompiled header shared by the test executables.\n")
foreach(group test gui_test)
  add_library(posturelab_${group}_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch_owner.cpp)
  set_target_properties(posturelab_${group}_pch PROPERTIES AUTOMOC OFF)
  if(group STREQUAL "gui_test")
    posturelab_test_usage(posturelab_${group}_pch ON)
  else()
    posturelab_test_usage(posturelab_${group}_pch OFF)
  endif()
  posturelab_precompile_headers(posturelab_${group}_pch ${_${group}_pch})
endforeach()

# Expected run time of the longest tests, so that a parallel ctest starts them first
# (ctest's own CTestCostData.txt takes over after the first run). Measured in the asan build.
set(_slow_tests test_gui_main_window 200 test_gui_plan_path 30 test_cli_plan 20)

file(GLOB_RECURSE POSTURELAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${POSTURELAB_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^test_gui_")
    posturelab_test_usage(${name} ON)
    posturelab_reuse_precompiled_headers(${name} posturelab_gui_test_pch)
  else()
    posturelab_test_usage(${name} OFF)
    posturelab_reuse_precompiled_headers(${name} posturelab_test_pch)
  endif()
  add_dependencies(${name} posturelab-cli)
  if(name MATCHES "^test_gui_" AND TARGET posturelab)
    add_dependencies(${name} posturelab)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
  list(FIND _slow_tests ${name} _slow)
  if(_slow GREATER_EQUAL 0)
    math(EXPR _slow "${_slow} + 1")
    list(GET _slow_tests ${_slow} _cost)
    set_tests_properties(${name} PROPERTIES COST ${_cost})
  endif()
endforeach()

# urdfdom (liburdfdom-dev) reads the URDF export back, in its test only.
find_package(urdfdom REQUIRED)
target_link_libraries(test_urdf_export PRIVATE urdfdom::urdfdom_model)

if(POSTURELAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# --- Packaging and fuzzing (helper "pkg"): the Debian package test (tests/packaging) and the
# libFuzzer targets built with clang++ (tests/fuzz). Run them with ctest -R 'packag|fuzz'.
# The asan preset turns both off: the default preset runs them already.
if(POSTURELAB_BUILD_PACKAGING_TESTS)
  add_subdirectory(packaging)
endif()
add_subdirectory(fuzz)
