# SPDX-License-Identifier: GPL-3.0-or-later
# The engine's API documentation: Doxygen HTML of the public headers (engine/public_headers.cmake,
# read through build/include/posturelab/ so that the pages name them as a consumer includes
# them: <posturelab/sim/simulation.hpp>) with docs/api/mainpage.md, into build/docs/api/html;
# every Doxygen warning fails it.
# `cmake --build build --target docs`; part of the default build when Doxygen is there
# (POSTURELAB_API_DOCS), installed with the engine's headers (component Development, the package
# posturelab-dev: share/doc/posturelab-dev/api), and built by the test api_docs (label docs)
# so that CI fails on a warning.
find_package(Doxygen 1.9)
option(POSTURELAB_API_DOCS "Build the engine's API documentation (Doxygen) with the default build" ${DOXYGEN_FOUND})
if(NOT DOXYGEN_FOUND)
  if(POSTURELAB_API_DOCS)
    message(FATAL_ERROR "POSTURELAB_API_DOCS needs Doxygen (apt-get install doxygen)")
  endif()
  return()
endif()

set(POSTURELAB_API_DOCS_DIR ${PROJECT_BINARY_DIR}/docs/api)
include(${PROJECT_SOURCE_DIR}/engine/public_headers.cmake)
set(_api_headers ${POSTURELAB_PUBLIC_HEADERS})
list(TRANSFORM _api_headers PREPEND ${PROJECT_SOURCE_DIR}/engine/)
# Doxygen's INPUT: the same files by their include name (the link made by engine/CMakeLists.txt).
set(POSTURELAB_API_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
set(POSTURELAB_API_DOCS_INPUT ${POSTURELAB_PUBLIC_HEADERS})
list(TRANSFORM POSTURELAB_API_DOCS_INPUT PREPEND ${POSTURELAB_API_INCLUDE_ROOT}/posturelab/)
list(JOIN POSTURELAB_API_DOCS_INPUT " " POSTURELAB_API_DOCS_INPUT)
configure_file(${PROJECT_SOURCE_DIR}/docs/api/Doxyfile.in ${POSTURELAB_API_DOCS_DIR}/Doxyfile @ONLY)
set(_api_stamp ${POSTURELAB_API_DOCS_DIR}/html/index.html)
add_custom_command(OUTPUT ${_api_stamp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${POSTURELAB_API_DOCS_DIR}/html
  COMMAND Doxygen::doxygen ${POSTURELAB_API_DOCS_DIR}/Doxyfile
  DEPENDS ${_api_headers} ${PROJECT_SOURCE_DIR}/docs/api/mainpage.md ${PROJECT_SOURCE_DIR}/tests/consumer/main.cpp
          ${POSTURELAB_API_DOCS_DIR}/Doxyfile
  WORKING_DIRECTORY ${POSTURELAB_API_DOCS_DIR}
  COMMENT "Doxygen: the engine's API documentation (docs/api/html)" VERBATIM)
if(POSTURELAB_API_DOCS)
  add_custom_target(docs ALL DEPENDS ${_api_stamp})
  install(DIRECTORY ${POSTURELAB_API_DOCS_DIR}/html/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/posturelab-dev/api
          COMPONENT Development)
else()
  add_custom_target(docs DEPENDS ${_api_stamp})
endif()

if(POSTURELAB_BUILD_TESTS)
  # Doxygen again from scratch into a scratch folder, so a warning fails even when the build
  # tree's pages are up to date.
  add_test(NAME api_docs
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=$<TARGET_FILE:Doxygen::doxygen>
                   -DDOXYFILE=${POSTURELAB_API_DOCS_DIR}/Doxyfile -DOUT=${PROJECT_BINARY_DIR}/tests/api_docs
                   -P ${PROJECT_SOURCE_DIR}/tests/docs/build_api_docs.cmake)
  set_tests_properties(api_docs PROPERTIES LABELS docs TIMEOUT 300 COST 5)
endif()
