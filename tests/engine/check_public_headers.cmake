# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DENGINE_DIR=<source>/engine -P check_public_headers.cmake: fails naming every problem
# of the public header list (engine/public_headers.cmake): a listed header that does not exist,
# a listed header that includes an engine header not on the list (the installed tree would not
# compile), and an engine file that still includes an engine header as "engine/…" instead of
# "posturelab/…" (the one spelling consumers and the engine share).
cmake_minimum_required(VERSION 3.25)
if(NOT IS_DIRECTORY "${ENGINE_DIR}")
  message(FATAL_ERROR "check_public_headers.cmake: ENGINE_DIR '${ENGINE_DIR}' is not a folder")
endif()
include("${ENGINE_DIR}/public_headers.cmake")
if(NOT POSTURELAB_PUBLIC_HEADERS)
  message(FATAL_ERROR "check_public_headers.cmake: engine/public_headers.cmake lists no header")
endif()

set(offenders "")
foreach(header IN LISTS POSTURELAB_PUBLIC_HEADERS)
  if(NOT EXISTS "${ENGINE_DIR}/${header}")
    list(APPEND offenders "engine/public_headers.cmake: ${header} is listed but does not exist")
    continue()
  endif()
  file(STRINGS "${ENGINE_DIR}/${header}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]posturelab/")
  foreach(line IN LISTS lines)
    string(REGEX MATCH "[\"<]posturelab/([^\">]+)[\">]" ignored "${line}")
    if(NOT CMAKE_MATCH_1 IN_LIST POSTURELAB_PUBLIC_HEADERS)
      list(APPEND offenders "engine/${header}: includes posturelab/${CMAKE_MATCH_1}, which is not public")
    endif()
  endforeach()
endforeach()

get_filename_component(source_dir "${ENGINE_DIR}/.." ABSOLUTE)
foreach(front engine widgets app python tests)
  file(GLOB_RECURSE sources "${source_dir}/${front}/*.hpp" "${source_dir}/${front}/*.cpp")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]engine/")
    foreach(line IN LISTS lines)
      file(RELATIVE_PATH relative "${source_dir}" "${source}")
      string(STRIP "${line}" line)
      list(APPEND offenders "${relative}: ${line} (write posturelab/… for an engine header)")
    endforeach()
  endforeach()
endforeach()

list(LENGTH POSTURELAB_PUBLIC_HEADERS count)
if(offenders)
  list(JOIN offenders "\n  " text)
  message(FATAL_ERROR "the public engine headers are not closed under includes:\n  ${text}")
endif()
message(STATUS "${count} public engine headers, closed under includes")
