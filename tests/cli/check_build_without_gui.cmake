# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DSOURCE_DIR=… -DWORK_DIR=… -DGENERATOR=… -DCXX_COMPILER=… [-DCXX_LAUNCHER=…]
#       -P check_build_without_gui.cmake
# Configures this source tree with POSTURELAB_BUILD_GUI=OFF (no tests, no benchmarks) in
# WORK_DIR, builds posturelab-cli alone and checks that: the configure never looked for Qt or
# QCustomPlot; the CLI links no Qt library; `run` works; `run --plots` refuses with exit 2,
# saying that it needs the GUI libraries, and writes nothing. Debug at -O0: what is checked is
# that it builds, not how fast it runs (and a build without ccache stays cheap).
cmake_minimum_required(VERSION 3.25)
foreach(variable SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "check_build_without_gui.cmake: ${variable} is not set")
  endif()
endforeach()

function(refuse message)
  message(FATAL_ERROR "build_without_gui: ${message}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(build ${WORK_DIR}/build)
set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
    -DPOSTURELAB_BUILD_GUI=OFF -DPOSTURELAB_BUILD_TESTS=OFF -DPOSTURELAB_BUILD_BENCHMARKS=OFF
    -DPOSTURELAB_WERROR=ON)
if(CXX_LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
execute_process(COMMAND ${configure} RESULT_VARIABLE status)
if(NOT (status EQUAL 0))
  refuse("configuring with POSTURELAB_BUILD_GUI=OFF failed (${status})")
endif()
file(STRINGS ${build}/CMakeCache.txt qt_entries REGEX "^(Qt6|Qt6Widgets|QCustomPlotQt6)_DIR:")
if(qt_entries)
  refuse("the configure looked for Qt: ${qt_entries}")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} --target posturelab-cli
                RESULT_VARIABLE status)
if(NOT (status EQUAL 0))
  refuse("building posturelab-cli with POSTURELAB_BUILD_GUI=OFF failed (${status})")
endif()
set(cli ${build}/app/posturelab-cli)

find_program(READELF readelf)
if(READELF)
  execute_process(COMMAND ${READELF} -d ${cli} OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
  if(NOT (status EQUAL 0))
    refuse("readelf -d ${cli} failed")
  endif()
  string(REGEX MATCHALL "\\[lib(Qt|qcustomplot)[^]]*\\]" qt_libraries "${dynamic}")
  if(qt_libraries)
    refuse("posturelab-cli links ${qt_libraries}")
  endif()
endif()

set(scene ${SOURCE_DIR}/scenes/paper.json)
execute_process(COMMAND ${cli} run ${scene} --controller feedforward
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT (status EQUAL 0))
  refuse("posturelab-cli run: exit ${status}: ${err}")
endif()
if(NOT (out MATCHES "feedforward"))
  refuse("posturelab-cli run printed no feedforward row: ${out}")
endif()

set(out_dir ${WORK_DIR}/out)
execute_process(COMMAND ${cli} run ${scene} --out ${out_dir} --plots png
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
message(STATUS "POSTURELAB_BUILD_GUI=OFF: posturelab-cli builds without Qt; run --plots says: ${err}")
