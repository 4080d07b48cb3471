# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DSOURCE_DIR=… -DWORK_DIR=… -DGENERATOR=… -DCXX_COMPILER=… -DCLI=… -P check_build_without_gui.cmake
# POSTURELAB_BUILD_GUI=OFF in two halves, so that the check costs seconds, not a second build
# of the engine:
# 1. Configures this source tree with POSTURELAB_BUILD_GUI=OFF (no tests, no benchmarks) in
#    WORK_DIR and checks that the configure never looked for Qt or QCustomPlot and that what
#    the build of posturelab-cli would run (ninja's command list) names no Qt, QCustomPlot or
#    widgets library and compiles each plot stand-in X_without_gui.cpp instead of X.cpp.
# 2. Runs CLI, the same CLI built in this tree (posturelab-cli-without-gui: the command objects
#    the GUI-less build compiles too, app/cli's plot stand-ins, no Qt): it links no Qt
#    library; `run` works; `run --plots` refuses with exit 2, saying that it needs the GUI
#    libraries, and writes nothing.
cmake_minimum_required(VERSION 3.25)
foreach(variable SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER CLI)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "check_build_without_gui.cmake: ${variable} is not set")
  endif()
endforeach()

function(refuse message)
  message(FATAL_ERROR "build_without_gui: ${message}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(build ${WORK_DIR}/build)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -G ${GENERATOR}
                        -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Debug
                        -DPOSTURELAB_BUILD_GUI=OFF -DPOSTURELAB_BUILD_TESTS=OFF
                        -DPOSTURELAB_BUILD_BENCHMARKS=OFF -DPOSTURELAB_WERROR=ON
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT (status EQUAL 0))
  refuse("configuring with POSTURELAB_BUILD_GUI=OFF failed (${status})")
endif()
file(STRINGS ${build}/CMakeCache.txt qt_entries REGEX "^(Qt6|Qt6Widgets|QCustomPlotQt6)_DIR:")
if(qt_entries)
  refuse("the configure looked for Qt: ${qt_entries}")
endif()

if(GENERATOR STREQUAL "Ninja")
  find_program(NINJA ninja REQUIRED)
  execute_process(COMMAND ${NINJA} -C ${build} -t commands posturelab-cli
                  OUTPUT_VARIABLE commands RESULT_VARIABLE status)
  if(NOT (status EQUAL 0))
    refuse("ninja -t commands posturelab-cli failed (${status})")
  endif()
  string(REGEX MATCHALL "[^ \n]*([Qq]t6|qcustomplot|posturelab_widgets|posturelab_gui)[^ \n]*" qt_words "${commands}")
  if(qt_words)
    list(REMOVE_DUPLICATES qt_words)
    refuse("building posturelab-cli without the GUI would use ${qt_words}")
  endif()
  file(GLOB stand_ins ${SOURCE_DIR}/app/cli/*_without_gui.cpp)
  foreach(stand_in IN LISTS stand_ins)
    get_filename_component(name ${stand_in} NAME)
    string(REPLACE "_without_gui.cpp" ".cpp" figures ${name})
    if(NOT commands MATCHES "/app/cli/${name}")
      refuse("building posturelab-cli without the GUI does not compile app/cli/${name}")
    endif()
    if(commands MATCHES "/app/cli/${figures}")
      refuse("building posturelab-cli without the GUI compiles app/cli/${figures}")
    endif()
  endforeach()
endif()

find_program(READELF readelf)
if(READELF)
  execute_process(COMMAND ${READELF} -d ${CLI} OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
  if(NOT (status EQUAL 0))
    refuse("readelf -d ${CLI} failed")
  endif()
  string(REGEX MATCHALL "\\[lib(Qt|qcustomplot)[^]]*\\]" qt_libraries "${dynamic}")
  if(qt_libraries)
    refuse("${CLI} links ${qt_libraries}")
  endif()
endif()

set(scene ${SOURCE_DIR}/scenes/paper.json)
execute_process(COMMAND ${CLI} run ${scene} --controller feedforward
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT (status EQUAL 0))
  refuse("posturelab-cli run: exit ${status}: ${err}")
endif()
if(NOT (out MATCHES "feedforward"))
  refuse("posturelab-cli run printed no feedforward row: ${out}")
endif()

set(out_dir ${WORK_DIR}/out)
execute_process(COMMAND ${CLI} run ${scene} --out ${out_dir} --plots png
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT (status EQUAL 2))
  refuse("run --plots without the GUI libraries: exit ${status}, expected 2")
endif()
if(NOT (err MATCHES "needs a build with the GUI libraries"))
  refuse("run --plots said: ${err}")
endif()
if(EXISTS "${out_dir}")
  refuse("run --plots without the GUI libraries wrote ${out_dir}")
endif()
message(STATUS "POSTURELAB_BUILD_GUI=OFF: configures without Qt; posturelab-cli without Qt says: ${err}")
