# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… -DSCENE=… -DGENERATOR=… -DCXX_COMPILER=…
#       [-DCXX_LAUNCHER=…] [-DBUILD_TYPE=…] [-DLINKER_FLAGS=…] -P run_consumer_test.cmake
# Installs the engine (component Development) of the build in BUILD_DIR into WORK_DIR/prefix,
# checks that exactly the public headers were installed, configures and builds tests/consumer
# against it (#include <posturelab/…>) and runs it on SCENE.
cmake_minimum_required(VERSION 3.25)
foreach(variable BUILD_DIR SOURCE_DIR WORK_DIR SCENE GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "run_consumer_test.cmake: ${variable} is not set")
  endif()
endforeach()

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "engine_package_consumer: ${what} failed (${status})")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
     --component Development)
# The installed headers are the public list (engine/public_headers.cmake), nothing more: no
# detail/, no internal helper.
include(${SOURCE_DIR}/engine/public_headers.cmake)
file(GLOB_RECURSE installed RELATIVE ${prefix}/include/posturelab ${prefix}/include/posturelab/*)
set(expected ${POSTURELAB_PUBLIC_HEADERS})
list(SORT installed)
list(SORT expected)
if(NOT installed STREQUAL expected)
  set(extra ${installed})
  list(REMOVE_ITEM extra ${expected})
  set(missing ${expected})
  list(REMOVE_ITEM missing ${installed})
  message(FATAL_ERROR "engine_package_consumer: the installed headers are not the public list; "
                      "installed but not public: ${extra}; public but not installed: ${missing}")
endif()
set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build
    -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(CXX_LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
if(BUILD_TYPE)
  list(APPEND configure -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
endif()
if(LINKER_FLAGS)
  list(APPEND configure "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
endif()
step("configuring tests/consumer" ${configure})
step("building tests/consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
step("running the consumer on ${SCENE}" ${WORK_DIR}/build/posturelab_consumer ${SCENE})
