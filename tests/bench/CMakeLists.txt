# SPDX-License-Identifier: GPL-3.0-or-later
# posturelab-bench: Google Benchmark cases, with MuJoCo's figures in the same run; with the GUI
# libraries also the cases of gui/ (the workbench's export code: videos).
file(GLOB POSTURELAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(POSTURELAB_BUILD_GUI)
  file(GLOB POSTURELAB_BENCH_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  list(APPEND POSTURELAB_BENCH_SOURCES ${POSTURELAB_BENCH_GUI_SOURCES})
endif()
add_executable(posturelab-bench ${POSTURELAB_BENCH_SOURCES})
target_include_directories(posturelab-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(posturelab-bench PRIVATE posturelab_engine benchmark::benchmark mujoco::mujoco posturelab_warnings)
if(POSTURELAB_BUILD_GUI)
  target_link_libraries(posturelab-bench PRIVATE posturelab_gui_lib)
endif()
target_compile_definitions(posturelab-bench PRIVATE POSTURELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
# The process-start rows (bench_around_loop.cpp) start the built CLI and a C++ hello world of
# the same build flags, the yardstick.
add_executable(posturelab-bench-hello hello/hello_world.cpp)
target_link_libraries(posturelab-bench-hello PRIVATE posturelab_warnings)
add_dependencies(posturelab-bench posturelab-bench-hello posturelab-cli)
target_compile_definitions(posturelab-bench PRIVATE POSTURELAB_CLI_PROGRAM="$<TARGET_FILE:posturelab-cli>"
                           POSTURELAB_HELLO_PROGRAM="$<TARGET_FILE:posturelab-bench-hello>")
