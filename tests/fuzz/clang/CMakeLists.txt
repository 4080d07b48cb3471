# SPDX-License-Identifier: GPL-3.0-or-later
# The fuzz targets, built apart from the main (GCC) build with Clang's libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer. tests/fuzz/CMakeLists.txt drives this
# project as an ExternalProject with CMAKE_CXX_COMPILER set to clang++.
cmake_minimum_required(VERSION 3.25)
project(PostureLabFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT POSTURELAB_SOURCE_DIR)
  message(FATAL_ERROR "set POSTURELAB_SOURCE_DIR to the PostureLab source tree")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# The engine files the scene loader pulls in; the linker names any that are missing.
set(scene_loader_sources io/scene_json.cpp io/scene_encoding.cpp io/scene_json_guard.cpp io/scene_json_error.cpp
    io/scene_json_pointer.cpp io/scene_reader.cpp io/scene_validation.cpp io/scene_file.cpp io/scene_writer.cpp
    io/scene_json_print.cpp model/scene.cpp model/scene_check.cpp model/model_path.cpp model/scene_edit.cpp
    model/simulation_settings.cpp model/arm_model.cpp core/temporary_files.cpp core/atomic_file.cpp
    core/message_text.cpp core/number_text.cpp core/result.cpp
    # a time-optimal scene's duration is resolved on load (sim/scene_timing: the retimer)
    sim/scene_timing.cpp control/time_optimal_scaling.cpp control/tabulated_timing.cpp
    control/time_scaling.cpp control/posture_path.cpp dynamics/inverse_dynamics.cpp
    dynamics/dynamics_workspace.cpp kinematics/posture_jacobian.cpp kinematics/serpenoid_curve.cpp
    core/batch_sin_cos.cpp)
list(TRANSFORM scene_loader_sources PREPEND ${POSTURELAB_SOURCE_DIR}/engine/)
add_library(fuzz_scene_loader_engine STATIC ${scene_loader_sources})
include(${POSTURELAB_SOURCE_DIR}/cmake/EngineIncludeRoot.cmake)
posturelab_engine_include_root(${POSTURELAB_SOURCE_DIR}/engine engine_include_root)
target_include_directories(fuzz_scene_loader_engine PUBLIC ${engine_include_root} ${POSTURELAB_SOURCE_DIR})
target_link_libraries(fuzz_scene_loader_engine
  PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json)
# The library is instrumented for coverage and sanitizers; only the target links the fuzzer main.
target_compile_options(fuzz_scene_loader_engine PRIVATE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_executable(fuzz_scene_loader ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_scene_loader.cpp)
target_link_libraries(fuzz_scene_loader PRIVATE fuzz_scene_loader_engine)
target_compile_options(fuzz_scene_loader PRIVATE ${sanitizers} -Wall -Wextra -Wpedantic -Werror)
target_link_options(fuzz_scene_loader PRIVATE ${sanitizers})
