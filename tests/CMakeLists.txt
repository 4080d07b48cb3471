# SPDX-License-Identifier: GPL-3.0-or-later
# Every tests/**/test_*.cpp is one QTest executable registered with CTest, run headless.
# A test links what it includes: the engine and QtTest always; posturelab_cli_lib when it
# includes app/cli/…, the workbench library for app/gui/…; a test_gui_* the plot widgets;
# MuJoCo for …mujoco… (support/mujoco_chain.hpp); it waits for posturelab-cli when it runs it
# (POSTURELAB_CLI_PATH). Without the GUI (POSTURELAB_BUILD_GUI=OFF) the test_gui_* are left out.
find_package(mujoco REQUIRED)
if(POSTURELAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

option(POSTURELAB_BUILD_PACKAGING_TESTS
       "Test the Debian package built from this tree (tests/packaging)" ON)

# This folder's precompiled headers follow POSTURELAB_PRECOMPILE_TEST_HEADERS (cmake/PrecompiledHeaders.cmake).
set(POSTURELAB_PRECOMPILE_HEADERS ${POSTURELAB_PRECOMPILE_TEST_HEADERS})

# What every test executable is compiled and linked with; test_gui_* also link the plot widgets
# (Qt Widgets, QCustomPlot: the same Qt definitions for the GUI PCH and every GUI test).
# The precompiled-header owners below get the same, so that their PCH fits every test.
function(posturelab_test_usage target gui)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE posturelab_engine Qt6::Test Boost::headers
                        posturelab_warnings)
  if(gui)
    target_link_libraries(${target} PRIVATE posturelab_widgets)
    target_compile_definitions(${target} PRIVATE POSTURELAB_GUI_PATH="$<TARGET_FILE:posturelab>")
  endif()
  target_compile_definitions(${target} PRIVATE
    POSTURELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    POSTURELAB_CLI_PATH="$<TARGET_FILE:posturelab-cli>")
  # The tests' own code at -O1 in the release build: what they exercise (engine, widgets, app)
  # stays -O3, and the optimizer's time on the test translation units (Eigen- and
  # QTest-heavy, minutes each at -O3) was most of the release build.
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  # With a PCH, GCC 12 no longer treats libstdc++'s inlined std::string code as a system header
  # and reports -Warray-bounds / -Wstringop-overflow false positives in it at -O1 -DNDEBUG
  # (std::string(…) + "…" in tests/engine/sim/test_simulation.cpp; under -fsanitize=thread at
  # -O1 in tests/support/scene_files.hpp too). Off for the release and tsan tests with a PCH
  # only: the asan build compiles the same test code with both on.
  if(POSTURELAB_PRECOMPILE_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE
      $<$<OR:$<CONFIG:Release>,$<BOOL:${POSTURELAB_SANITIZE_THREAD}>>:-Wno-array-bounds -Wno-stringop-overflow>)
  endif()
endfunction()

# One PCH for the non-GUI tests and one for the GUI tests (QtTest itself differs with
# QT_WIDGETS_LIB), each owned by an object library of one empty source, so that no test waits
# for another test to be built.
set(_test_pch ${POSTURELAB_PCH_STANDARD} ${POSTURELAB_PCH_EIGEN} <QtTest> <atomic> <random>)
set(_gui_test_pch ${_test_pch} <QtWidgets> <qcustomplot.h>)
set(_test_groups test)
if(POSTURELAB_BUILD_GUI)
  list(APPEND _test_groups gui_test)
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pch_owner.cpp
     CONTENT "// Owner of a precompiled header shared by the test executables.\n")
foreach(group IN LISTS _test_groups)
  add_library(posturelab_${group}_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch_owner.cpp)
  set_target_properties(posturelab_${group}_pch PROPERTIES AUTOMOC OFF)
  if(group STREQUAL "gui_test")
    posturelab_test_usage(posturelab_${group}_pch ON)
  else()
    posturelab_test_usage(posturelab_${group}_pch OFF)
  endif()
  posturelab_precompile_headers(posturelab_${group}_pch ${_${group}_pch})
endforeach()

# Expected run time of the longest tests [s], so that a parallel ctest starts them first and
# no long test is left to run alone at the end (a fresh CI tree has no CTestCostData.txt, which
# takes over after the first run). Measured in the asan build (ctest's times, loaded machine);
# the release build has the same order.
set(_slow_tests test_gui_main_window 42 test_box2d_plant 13 test_cli_hostile 13
                test_gui_export_view 9 test_cli_sweep 8 test_gui_plot_export 7
                test_gui_stability_dock 7 test_scene_hostile 6 test_cli_stability 6
                test_cli_run 5 test_cli_script_output 5 test_tip_path_tracker 4
                test_gui_replay_report 40 test_gui_render_video 8
                test_gui_number_fields 30 test_stability_suggestion 15)

# Tests of threaded code (label "threads": `ctest -L threads`, the subset for the tsan preset,
# CMakePresets.json tsan-threads): the GUI's background jobs and their cancels and supersedes,
# runScene's per-controller threads, the sweep's workers, the obstacle map, the tip-path tool,
# the path planner, the phase plane's retiming, the animation export (test_gui_export_view),
# the video and replay export (test_gui_export_share), the stability dock, and
# concurrent processes on one output folder (and, in the tsan build, the Python module's
# threads: python/CMakeLists.txt).
set(_threaded_tests test_gui_debounced_job test_gui_stale_results test_gui_cancel_run test_gui_stability_dock
                    test_gui_export_view test_gui_job_progress_dialog test_obstacle_map test_run_scene
                    test_scene_run test_sweep test_cli_sweep test_tip_path_tracker test_cli_output_lock
                    test_gui_debounced_job_stress test_gui_plan_path test_gui_tip_path_tool test_gui_phase_plane
                    test_gui_export_share)

# A QTest executable with a QSKIP and no failure is reported by ctest as skipped, not passed
# (its last line: "Totals: 5 passed, 0 failed, 1 skipped, …"). A failure beside the skip
# does not match, so ctest still reports the failure.
set(POSTURELAB_QTEST_SKIPPED "Totals: [0-9]+ passed, 0 failed, [1-9][0-9]* skipped")

file(GLOB_RECURSE POSTURELAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${POSTURELAB_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  set(gui OFF)
  if(name MATCHES "^test_gui_")
    set(gui ON)
    if(NOT POSTURELAB_BUILD_GUI)
      continue()
    endif()
  endif()
  add_executable(${name} ${source})
  # build/tests/<folder>/test_x, as the source tests/<folder>/test_x.cpp
  file(RELATIVE_PATH _relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  get_filename_component(_folder ${_relative} DIRECTORY)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${_folder})
  posturelab_test_usage(${name} ${gui})
  if(gui)
    posturelab_reuse_precompiled_headers(${name} posturelab_gui_test_pch)
  else()
    posturelab_reuse_precompiled_headers(${name} posturelab_test_pch)
  endif()
  file(STRINGS ${source} _includes REGEX "^[ \t]*#[ \t]*include")
  if(_includes MATCHES "\"app/cli/")
    target_link_libraries(${name} PRIVATE posturelab_cli_lib)
  endif()
  if(_includes MATCHES "\"app/gui/")
    target_link_libraries(${name} PRIVATE posturelab_gui_lib)
  endif()
  if(_includes MATCHES "<libavformat/|support/video_probe")
    target_link_libraries(${name} PRIVATE PkgConfig::POSTURELAB_FFMPEG)
  endif()
  if(_includes MATCHES "[<\"][^>\"]*mujoco")
    target_link_libraries(${name} PRIVATE mujoco::mujoco)
  endif()
  file(STRINGS ${source} _runs_cli REGEX "POSTURELAB_CLI_PATH" LIMIT_COUNT 1)
  if(_runs_cli)
    add_dependencies(${name} posturelab-cli)
  endif()
  file(STRINGS ${source} _runs_gui REGEX "POSTURELAB_GUI_PATH" LIMIT_COUNT 1)
  if(_runs_gui AND TARGET posturelab)
    add_dependencies(${name} posturelab)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600
                       SKIP_REGULAR_EXPRESSION "${POSTURELAB_QTEST_SKIPPED}")
  if(name IN_LIST _threaded_tests)
    set_tests_properties(${name} PROPERTIES LABELS threads)
  endif()
  list(FIND _slow_tests ${name} _slow)
  if(_slow GREATER_EQUAL 0)
    math(EXPR _slow "${_slow} + 1")
    list(GET _slow_tests ${_slow} _cost)
    set_tests_properties(${name} PROPERTIES COST ${_cost})
  endif()
endforeach()

# Everything the "threads" label runs, to build alone: CI's tsan-threads workflow builds this
# target in build-tsan (and the Python module: python/CMakeLists.txt), not the whole tsan tree.
add_custom_target(posturelab_threaded_tests)
foreach(name ${_threaded_tests})
  if(TARGET ${name})
    add_dependencies(posturelab_threaded_tests ${name})
  endif()
endforeach()

# The monkey (app/gui/monkey): 60 s of random real events on the workbench, offscreen, in the
# release build (label "monkey"); its settings and autosaves in the build tree, never the user's.
# Each further seed is a regression test for what that seed once found (docs/reliability.md).
if(TARGET posturelab AND NOT POSTURELAB_ANY_SANITIZER)
  set(_monkey_home ${CMAKE_CURRENT_BINARY_DIR}/monkey)
  # Seed 4 once froze the GUI thread 2–3 s drawing a strongly curled serpenoid (sampleSerpenoid);
  # seed 5 froze it stroking 20000 px wide links zoomed in (paintArm), then ended in an uncaught
  # std::bad_alloc off the GUI thread and hung at exit on a tip-path thread that missed its cancel.
  # Seed 23 ended in an uncaught std::bad_alloc on the GUI thread: the playback's collision
  # report of a 100000-link arm reserved room for every pair of links (World::makeReport, 40 GB;
  # its regression: test_world), after 1745–1770 events (about 90 s of the release build).
  foreach(_seed_seconds "1:60" "4:30" "5:30" "23:100")
    string(REPLACE ":" ";" _pair ${_seed_seconds})
    list(GET _pair 0 _seed)
    list(GET _pair 1 _seconds)
    set(_home ${_monkey_home}/seed-${_seed})
    file(MAKE_DIRECTORY ${_home})
    add_test(NAME gui_monkey_${_seed}
      COMMAND posturelab --monkey ${_seed} --seconds ${_seconds} --log ${_home}/monkey-${_seed}.log)
    # Not RUN_SERIAL: the hang watchdog counts the GUI thread's CPU time (2 s without the event
    # loop turning), so tests beside it on the other core do not stretch it; each seed has its own
    # settings, state and cache folders. COST: started early, as the long test it is.
    set_tests_properties(gui_monkey_${_seed} PROPERTIES LABELS monkey TIMEOUT 600 COST ${_seconds}
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${_home}/config;XDG_STATE_HOME=${_home}/state;XDG_CACHE_HOME=${_home}/cache")
  endforeach()
endif()

# The engine never includes Qt (the layers: engine ← widgets ← app).
add_test(NAME engine_includes_no_qt
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
          -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/check_no_qt.cmake)

# Every engine include points down the layers (engine/CMakeLists.txt): interfaces below what
# implements them, no folder reaching above itself.
add_test(NAME engine_layers_point_down
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
          -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/check_layers.cmake)

# The installed headers (engine/public_headers.cmake) are closed under includes, and every
# engine header is included as posturelab/… (the spelling a consumer of the package uses).
add_test(NAME engine_public_headers_closed
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
          -P ${CMAKE_CURRENT_SOURCE_DIR}/engine/check_public_headers.cmake)

# The engine and the CLI build without Qt Widgets and QCustomPlot (POSTURELAB_BUILD_GUI=OFF): a
# configure of that build below this build tree, checked without building it, and the same CLI
# built here from the same objects (app/CMakeLists.txt: posturelab-cli-without-gui). Not again
# under the sanitizers: the question is the same.
if(POSTURELAB_BUILD_GUI AND NOT POSTURELAB_ANY_SANITIZER)
  add_test(NAME build_without_gui
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/without_gui
            -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            -DCLI=$<TARGET_FILE:posturelab-cli-without-gui>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_build_without_gui.cmake)
  set_tests_properties(build_without_gui PROPERTIES TIMEOUT 300)
endif()

# posturelab-cli links no Qt and no OMPL and hands figures and plans to posturelab-cli-full
# (app/cli/helper_hand_over.hpp), which draws the same files. Not under the sanitizers: their
# Debug link keeps libompl among posturelab-cli's NEEDED entries (why is not found yet); what
# ships is the release link, which the release suite checks.
if(TARGET posturelab-cli-full AND NOT POSTURELAB_ANY_SANITIZER)
  add_test(NAME cli_hand_over
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:posturelab-cli> -DHELPER=$<TARGET_FILE:posturelab-cli-full>
            -DSCENE=${PROJECT_SOURCE_DIR}/scenes/paper.json -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_hand_over
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli_hand_over.cmake)
  set_tests_properties(cli_hand_over PROPERTIES TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# An outside CMake project builds against `cmake --install` of this build and runs the paper
# scene (tests/consumer, cmake/EngineExport.cmake).
set(_consumer_linker_flags "")
if(POSTURELAB_SANITIZE)
  set(_consumer_linker_flags "-fsanitize=address,undefined")
elseif(POSTURELAB_SANITIZE_THREAD)
  set(_consumer_linker_flags "-fsanitize=thread")
endif()
add_test(NAME engine_package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DSCENE=${PROJECT_SOURCE_DIR}/scenes/paper.json
          -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DLINKER_FLAGS=${_consumer_linker_flags}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(engine_package_consumer PROPERTIES TIMEOUT 300)

# urdfdom (liburdfdom-dev) reads the URDF export back, in its test only.
find_package(urdfdom REQUIRED)
target_link_libraries(test_urdf_export PRIVATE urdfdom::urdfdom_model)

if(POSTURELAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# --- Sweeps on a real Slurm (tests/cluster, label cluster): ctest -L cluster.
add_subdirectory(cluster)

# --- Packaging and fuzzing (helper "pkg"): the Debian package test (tests/packaging) and the
# libFuzzer targets built with clang++ (tests/fuzz). Run them with ctest -R 'packag|fuzz'.
# The asan preset turns both off: the default preset runs them already.
if(POSTURELAB_BUILD_PACKAGING_TESTS)
  add_subdirectory(packaging)
endif()
add_subdirectory(fuzz)
