# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzing the scene loader (included from the end of tests/CMakeLists.txt).
# The main build uses GCC; libFuzzer needs Clang, so the fuzz targets are a separate CMake
# project (tests/fuzz/clang) built with clang++ as an ExternalProject inside this build tree.
# CTest then replays the seeds and every file in regressions/ and fuzzes for a bounded time.
include(ExternalProject)

find_program(POSTURELAB_FUZZ_CXX NAMES clang++-14 clang++ DOC "Clang C++ compiler with libFuzzer")
set(_fuzz_default OFF)
if(POSTURELAB_FUZZ_CXX)
  set(_fuzz_default ON)
endif()
option(POSTURELAB_BUILD_FUZZERS "Build the libFuzzer targets with clang++ and run them as tests"
       ${_fuzz_default})
set(POSTURELAB_FUZZ_SECONDS 45 CACHE STRING "Time budget of the fuzz_scene_loader test [s]")
set(POSTURELAB_FUZZ_RUNS 3000000 CACHE STRING "Input budget of the fuzz_scene_loader test")
# A fixed seed makes the test's inputs the same on every run (a CI failure can be replayed and
# does not depend on luck); 0 lets libFuzzer pick one, for fuzzing by hand.
set(POSTURELAB_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the fuzz_scene_loader test (0: random)")

if(POSTURELAB_BUILD_FUZZERS)
  if(NOT POSTURELAB_FUZZ_CXX)
    message(FATAL_ERROR "POSTURELAB_BUILD_FUZZERS is ON but no clang++ was found "
                        "(packaging/install-deps.sh installs clang and libclang-rt-14-dev)")
  endif()
  set(_fuzz_binary_dir ${CMAKE_CURRENT_BINARY_DIR}/clang)
  ExternalProject_Add(posturelab_fuzzers
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
    BINARY_DIR ${_fuzz_binary_dir}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${POSTURELAB_FUZZ_CXX}
               -DCMAKE_BUILD_TYPE=RelWithDebInfo
               -DPOSTURELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${_fuzz_binary_dir} --parallel 2
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${_fuzz_binary_dir}/fuzz_scene_loader)

  add_test(NAME fuzz_scene_loader
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh
            ${_fuzz_binary_dir}/fuzz_scene_loader
            ${CMAKE_CURRENT_BINARY_DIR}/scene_loader
            ${POSTURELAB_FUZZ_SECONDS} ${POSTURELAB_FUZZ_RUNS}
            ${CMAKE_CURRENT_SOURCE_DIR}/scene.dict
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions
            ${CMAKE_CURRENT_SOURCE_DIR}/seeds
            ${PROJECT_SOURCE_DIR}/scenes)
  # COST: it runs for its whole time budget, so a parallel ctest starts it first.
  set_tests_properties(fuzz_scene_loader PROPERTIES TIMEOUT 300 COST ${POSTURELAB_FUZZ_SECONDS}
    ENVIRONMENT "ASAN_OPTIONS=abort_on_error=0:detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;POSTURELAB_FUZZ_SEED=${POSTURELAB_FUZZ_SEED}")
endif()
