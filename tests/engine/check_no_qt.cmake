# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DENGINE_DIR=<source>/engine -P check_no_qt.cmake: fails naming every engine file that
# includes a Qt header (<Q…>, <Qt…/…>, "Q….h"), or mentions Qt's moc macros. The engine never
# uses Qt (docs/design.md, layers); the fronts do.
cmake_minimum_required(VERSION 3.25)
if(NOT IS_DIRECTORY "${ENGINE_DIR}")
  message(FATAL_ERROR "check_no_qt.cmake: ENGINE_DIR '${ENGINE_DIR}' is not a folder")
endif()
file(GLOB_RECURSE sources "${ENGINE_DIR}/*.hpp" "${ENGINE_DIR}/*.h" "${ENGINE_DIR}/*.cpp")
set(offenders "")
foreach(source IN LISTS sources)
  file(STRINGS "${source}" lines
       REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](Q[A-Za-z0-9_]*|Qt[A-Za-z0-9_]*/[^>\"]*)[>\"]|Q_OBJECT|Q_GADGET")
  foreach(line IN LISTS lines)
    file(RELATIVE_PATH relative "${ENGINE_DIR}/.." "${source}")
    string(STRIP "${line}" line)
    list(APPEND offenders "${relative}: ${line}")
  endforeach()
endforeach()
list(LENGTH sources count)
if(offenders)
  list(JOIN offenders "\n  " text)
  message(FATAL_ERROR "the engine must not use Qt; found:\n  ${text}")
endif()
message(STATUS "${count} engine files, none includes a Qt header")
