# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(PostureLab VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Workbench for curve-constrained hyper-redundant manipulators")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors in CI (CI=true in the environment) or when asked for.
set(_werror_default OFF)
if("$ENV{CI}" STREQUAL "true")
  set(_werror_default ON)
endif()
option(POSTURELAB_WERROR "Treat compiler warnings as errors" ${_werror_default})
option(POSTURELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POSTURELAB_SANITIZE_THREAD "Build with ThreadSanitizer (the tsan preset; not with POSTURELAB_SANITIZE)" OFF)
option(POSTURELAB_BUILD_GUI "Build the Qt workbench" ON)
option(POSTURELAB_BUILD_TESTS "Build the tests" ON)
option(POSTURELAB_BUILD_BENCHMARKS "Build the benchmarks" ON)

add_library(posturelab_warnings INTERFACE)
# GCC 12 at -O3 reports false positives inside libstdc++: -Wrestrict in string concatenation
# (GCC bug 105329) and -Wmaybe-uninitialized when std::variant / std::optional members are
# copied (GCC bug 107138 and relatives). Those two are off for GCC; -Wuninitialized and
# everything else stay on, and clang (the fuzzer build) keeps them all.
target_compile_options(posturelab_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>
                       $<$<BOOL:${POSTURELAB_WERROR}>:-Werror>)
if(POSTURELAB_SANITIZE AND POSTURELAB_SANITIZE_THREAD)
  message(FATAL_ERROR "POSTURELAB_SANITIZE and POSTURELAB_SANITIZE_THREAD exclude each other "
                      "(ThreadSanitizer cannot be combined with AddressSanitizer)")
endif()
# Any sanitizer: what an instrumented build leaves out (hardening, the Python module, the checks
# that ask the same question of the release build) follows this.
set(POSTURELAB_ANY_SANITIZER OFF)
if(POSTURELAB_SANITIZE OR POSTURELAB_SANITIZE_THREAD)
  set(POSTURELAB_ANY_SANITIZER ON)
endif()
if(POSTURELAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer (docs/building.md): Qt's own libraries are not instrumented; the tsan test
# preset reads tests/tsan.supp, which names Qt and system libraries only.
if(POSTURELAB_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Hardening, as Debian builds its packages (lintian checks the packaged binaries):
# relocations read-only and bound at load (full RELRO, -z relro -z now) always; fortified libc
# calls where the compiler knows buffer sizes (_FORTIFY_SOURCE=2) and the strong stack
# protector with POSTURELAB_HARDENING, on by default except in Debug builds (_FORTIFY_SOURCE
# needs optimization, and Debug is the sanitizer build, whose own checks replace it).
add_link_options(-Wl,-z,relro -Wl,-z,now)
set(_hardening_default ON)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_hardening_default OFF)
endif()
option(POSTURELAB_HARDENING "Compile with _FORTIFY_SOURCE=2 and -fstack-protector-strong"
       ${_hardening_default})
if(POSTURELAB_HARDENING AND NOT POSTURELAB_ANY_SANITIZER)
  add_compile_options(-fstack-protector-strong
                      $<$<NOT:$<CONFIG:Debug>>:-U_FORTIFY_SOURCE> $<$<NOT:$<CONFIG:Debug>>:-D_FORTIFY_SOURCE=2>)
endif()

# ccache (packaging/install-deps.sh installs it) under every compile, unless a launcher is set:
# paths below the source folder are hashed relative to it and the working folder is not hashed,
# so that a fresh clone in another folder (CI's) reuses what an earlier build compiled;
# precompiled headers are cached with pch_defines,time_macros (ccache's manual, "Precompiled headers").
option(POSTURELAB_CCACHE "Compile through ccache when it is installed" ON)
find_program(POSTURELAB_CCACHE_PROGRAM ccache)
if(POSTURELAB_CCACHE AND POSTURELAB_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # One program (a script in the build folder), so that the launcher passes through test
  # command lines (tests/consumer) as one argument.
  set(_ccache_launcher ${PROJECT_BINARY_DIR}/ccache-launcher)
  file(CONFIGURE OUTPUT ${_ccache_launcher} @ONLY CONTENT [[#!/bin/sh
# Written by CMake (POSTURELAB_CCACHE): the compiler through ccache, paths relative to the sources.
CCACHE_BASEDIR='@PROJECT_SOURCE_DIR@' CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime exec '@POSTURELAB_CCACHE_PROGRAM@' "$@"
]])
  file(CHMOD ${_ccache_launcher} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
       WORLD_READ WORLD_EXECUTE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_ccache_launcher})
endif()

# lld links the ~45 executables about 3x faster than ld.bfd (an asan test executable: 1.7 s
# against 5.0 s of CPU), which is most of a build's link time.
find_program(POSTURELAB_LLD NAMES ld.lld DOC "LLVM's linker (packaging/install-deps.sh installs lld)")
set(_lld_default OFF)
if(POSTURELAB_LLD AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_lld_default ON)
endif()
option(POSTURELAB_USE_LLD "Link with lld (-fuse-ld=lld)" ${_lld_default})
if(POSTURELAB_USE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 2.1 REQUIRED CONFIG)

include(cmake/PrecompiledHeaders.cmake)
include(GNUInstallDirs)
# Every install rule names its component, one per Debian package (cmake/Packaging.cmake: cli,
# workbench, python, Development); one without would land in Unassigned, which Packaging.cmake
# refuses.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME Unassigned)
# The engine's public headers install as <prefix>/include/posturelab/<folder>/<file>.hpp.
set(POSTURELAB_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/posturelab)
add_subdirectory(engine)
# Qt: the workbench and the plot widgets need Widgets and QCustomPlot (also for
# `posturelab-cli run --plots`, which renders the workbench's figures offscreen); the tests need
# QtTest. POSTURELAB_BUILD_GUI=OFF builds the engine and a CLI without any Qt (its --plots
# then says that it needs the GUI libraries).
if(POSTURELAB_BUILD_GUI OR POSTURELAB_BUILD_TESTS)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
endif()
if(POSTURELAB_BUILD_GUI)
  # Test: the workbench's --monkey sends its events through QTest (app/gui/monkey).
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Test)
  find_package(QCustomPlotQt6 REQUIRED)
  add_subdirectory(widgets)
endif()
if(POSTURELAB_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
endif()
add_subdirectory(app)

posturelab_precompile_headers(posturelab_core ${POSTURELAB_PCH_STANDARD} ${POSTURELAB_PCH_EIGEN})
get_property(_engine_libraries GLOBAL PROPERTY POSTURELAB_ENGINE_LIBRARIES)
foreach(library IN LISTS _engine_libraries)
  if(NOT library STREQUAL "posturelab_core")
    posturelab_reuse_precompiled_headers(${library} posturelab_core)
  endif()
endforeach()
posturelab_precompile_headers(posturelab_cli_core ${POSTURELAB_PCH_STANDARD} ${POSTURELAB_PCH_EIGEN})
if(POSTURELAB_BUILD_GUI)
  # qcustomplot.h includes the QtPrintSupport and QtWidgets umbrella headers.
  posturelab_precompile_headers(posturelab_widgets ${POSTURELAB_PCH_STANDARD}
                                ${POSTURELAB_PCH_EIGEN} <QtWidgets> <qcustomplot.h>)
  posturelab_reuse_precompiled_headers(posturelab_gui_lib posturelab_widgets)
endif()

if(POSTURELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Python module (after the tests: its pytest suite is registered with CTest). Not in the
# ASan build: an ASan-instrumented extension cannot load into the uninstrumented python3
# unless the sanitizer runtimes are preloaded into the interpreter (the release build tests it).
# In the tsan build it is built for its threads test alone, run with libtsan preloaded into
# Debian's python3 (python/CMakeLists.txt).
option(POSTURELAB_BUILD_PYTHON "Build the Python module posturelab (pybind11)" ON)
if(POSTURELAB_BUILD_PYTHON AND (NOT POSTURELAB_ANY_SANITIZER OR POSTURELAB_SANITIZE_THREAD))
  add_subdirectory(python)
endif()

include(cmake/ApiDocs.cmake)
include(cmake/EngineExport.cmake)
include(cmake/Packaging.cmake)
