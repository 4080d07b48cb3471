# SPDX-License-Identifier: GPL-3.0-or-later
# Test api_docs (cmake/ApiDocs.cmake): the engine's API documentation from scratch into OUT with
# the build's Doxyfile (WARN_AS_ERROR): fails on any Doxygen warning, naming it, and checks that
# the main page with its data flow and its example was written.
#   cmake -DDOXYGEN=… -DDOXYFILE=… -DOUT=… -P build_api_docs.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/Doxyfile "@INCLUDE = ${DOXYFILE}\nOUTPUT_DIRECTORY = ${OUT}\n")
execute_process(COMMAND ${DOXYGEN} ${OUT}/Doxyfile WORKING_DIRECTORY ${OUT}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0 OR errors MATCHES "warning|error")
  message(FATAL_ERROR "doxygen failed (exit ${status}):\n${errors}")
endif()
file(READ ${OUT}/html/index.html page)
foreach(expected "PostureLab engine API" "scene → run → trace" "posturelab_consumer SCENE" "loadSceneFile")
  string(FIND "${page}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "html/index.html lacks '${expected}'")
  endif()
endforeach()
file(GLOB pages ${OUT}/html/*.html)
list(LENGTH pages count)
message(STATUS "doxygen: no warning, ${count} pages in ${OUT}/html")
