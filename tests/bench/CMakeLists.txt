# SPDX-License-Identifier: GPL-3.0-or-later
# posturelab-bench: Google Benchmark cases, with MuJoCo's figures in the same run.
file(GLOB POSTURELAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(posturelab-bench ${POSTURELAB_BENCH_SOURCES})
target_include_directories(posturelab-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(posturelab-bench PRIVATE posturelab_engine benchmark::benchmark mujoco::mujoco posturelab_warnings)
target_compile_definitions(posturelab-bench PRIVATE POSTURELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
