# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DCLI=… -DHELPER=… -DSCENE=… -DWORK_DIR=… -P check_cli_hand_over.cmake
# posturelab-cli links neither Qt nor OMPL and hands figures and plans to its helper
# (app/cli/helper_hand_over.hpp):
# 1. CLI's dynamic section names no Qt, QCustomPlot or OMPL library.
# 2. `run SCENE --out DIR --plots svg` through CLI writes the same figures, trace and summary
#    rows as the helper itself does (the helper is what draws).
# 3. A copy of CLI without its helper beside it (nor in ../libexec/posturelab): `run` works;
#    `run --plots svg` and `plan` exit 1 naming the helper and the package posturelab that
#    installs it, and write nothing.
cmake_minimum_required(VERSION 3.25)
foreach(variable CLI HELPER SCENE WORK_DIR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "check_cli_hand_over.cmake: ${variable} is not set")
  endif()
endforeach()

function(refuse message)
  message(FATAL_ERROR "cli_hand_over: ${message}")
endfunction()

find_program(READELF readelf REQUIRED)
execute_process(COMMAND ${READELF} -d ${CLI} OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
if(NOT (status EQUAL 0))
  refuse("readelf -d ${CLI} failed (${status})")
endif()
string(REGEX MATCHALL "NEEDED[^\n]*\\[[^]\n]*(Qt6|qcustomplot|ompl)[^]\n]*\\]" heavy "${dynamic}")
if(heavy)
  refuse("posturelab-cli links ${heavy}")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
foreach(program CLI HELPER)
  execute_process(COMMAND ${${program}} run ${SCENE} --out ${WORK_DIR}/${program} --plots svg
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE errors)
  if(NOT (status EQUAL 0))
    refuse("${${program}} run --plots svg exited ${status}: ${errors}")
  endif()
endforeach()
foreach(file errors.svg torques-feedforward.svg trace-feedforward.csv)
  if(NOT EXISTS ${WORK_DIR}/CLI/${file})
    refuse("posturelab-cli run --plots svg wrote no ${file}")
  endif()
  file(SHA256 ${WORK_DIR}/CLI/${file} through_cli)
  file(SHA256 ${WORK_DIR}/HELPER/${file} by_helper)
  if(NOT through_cli STREQUAL by_helper)
    refuse("${file} differs between posturelab-cli and its helper")
  endif()
endforeach()

set(alone ${WORK_DIR}/alone)
file(MAKE_DIRECTORY ${alone})
file(COPY ${CLI} DESTINATION ${alone})
get_filename_component(name ${CLI} NAME)
execute_process(COMMAND ${alone}/${name} run ${SCENE} RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
if(NOT (status EQUAL 0))
  refuse("posturelab-cli without its helper: run exited ${status}")
endif()
foreach(arguments "run;${SCENE};--out;${alone}/figures;--plots;svg" "plan;${SCENE};--goal-tip;0.6;0.3")
  execute_process(COMMAND ${alone}/${name} ${arguments} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE errors)
  if(NOT (status EQUAL 1) OR NOT errors MATCHES "posturelab-cli-full"
     OR NOT errors MATCHES "in the package posturelab \\(apt install posturelab\\)")
    refuse("posturelab-cli without its helper, ${arguments}: exit ${status}, '${errors}' (expected 1 "
           "naming posturelab-cli-full and the package posturelab that installs it)")
  endif()
  if(EXISTS ${alone}/figures OR NOT out STREQUAL "")
    refuse("posturelab-cli without its helper, ${arguments}: wrote something")
  endif()
endforeach()
