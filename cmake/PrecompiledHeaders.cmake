# SPDX-License-Identifier: GPL-3.0-or-later
# Precompiled headers (target_precompile_headers) for the build's most repeated parsing: Qt's
# module headers (<QtTest> pulls all of QtCore; <qcustomplot.h> pulls the QtPrintSupport and
# QtWidgets umbrellas), Eigen and the standard library. Measured on the test executables of
# the asan build: a test translation unit that spends ~8 s of CPU without one spends ~3 s with
# it (GCC 12). Only third-party and standard headers go in, never ours, so a PCH is rebuilt
# only when the toolchain or the flags change.
#
# A GCC PCH is used only when the flags that affect it (optimization level, -g level, -pedantic,
# the sanitizers, macros the headers test) are the same; CMake adds -Winvalid-pch, and with
# POSTURELAB_WERROR an unusable PCH fails the build instead of silently costing time.
#
# On by default only in the asan preset: with the PCH, GCC 12 at -O3 (the release build) reports
# a -Wstringop-overflow false positive inside libstdc++'s char_traits.h in
# engine/planning/posture_planner.cpp that it does not report without one, and -O3 spends most of a
# translation unit's time after parsing anyway.
option(POSTURELAB_PRECOMPILE_HEADERS "Precompile the third-party headers of libraries and tests" OFF)
# The tests alone (tests/CMakeLists.txt), also in a release build: a test translation unit
# at -O1 spends most of its time parsing QtTest, Eigen and the standard library
# (tests/engine/sim/test_simulation.cpp: 5.4 s of CPU without, 1.8 s with the PCH; the PCH
# itself 16 s, the GUI tests' 22 s).
option(POSTURELAB_PRECOMPILE_TEST_HEADERS "Precompile the third-party headers of the tests"
       ${POSTURELAB_PRECOMPILE_HEADERS})

set(POSTURELAB_PCH_STANDARD <algorithm> <cmath> <functional> <memory> <optional> <string>
    <string_view> <utility> <variant> <vector>)
set(POSTURELAB_PCH_EIGEN <Eigen/Core> <Eigen/Dense>)

# Marks the sources of `target` that #define something before a later #include (say
# EIGEN_RUNTIME_NO_MALLOC before <Eigen/Core>) SKIP_PRECOMPILE_HEADERS: a PCH is included
# first and would see the header before the macro. `#include "….moc"` at the end does not count.
function(posturelab_skip_pch_for_early_defines target)
  get_target_property(sources ${target} SOURCES)
  get_target_property(source_dir ${target} SOURCE_DIR)
  foreach(source ${sources})
    if(NOT source MATCHES "\\.(c|cc|cpp|cxx)$")
      continue()
    endif()
    if(NOT IS_ABSOLUTE "${source}")
      set(source "${source_dir}/${source}")
    endif()
    if(NOT EXISTS "${source}")
      continue()
    endif()
    file(STRINGS "${source}" directives REGEX "^[ \t]*#[ \t]*(define|include)[ \t]")
    set(defined OFF)
    foreach(directive IN LISTS directives)
      if(directive MATCHES "^[ \t]*#[ \t]*define")
        set(defined ON)
      elseif(defined AND NOT directive MATCHES "\\.moc\"")
        set_source_files_properties("${source}" TARGET_DIRECTORY ${target}
                                    PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
        break()
      endif()
    endforeach()
  endforeach()
endfunction()

# posturelab_precompile_headers(<target> <header>...): `target` gets its own PCH of <header>...
function(posturelab_precompile_headers target)
  if(NOT POSTURELAB_PRECOMPILE_HEADERS)
    return()
  endif()
  target_precompile_headers(${target} PRIVATE ${ARGN})
  posturelab_skip_pch_for_early_defines(${target})
endfunction()

# posturelab_reuse_precompiled_headers(<target> <owner>): `target` uses the PCH of `owner`,
# which must be compiled with the same flags and definitions.
function(posturelab_reuse_precompiled_headers target owner)
  if(NOT POSTURELAB_PRECOMPILE_HEADERS)
    return()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${owner})
  posturelab_skip_pch_for_early_defines(${target})
endfunction()
