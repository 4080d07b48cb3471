# SPDX-License-Identifier: GPL-3.0-or-later
# The workbench's translations (docs/translations.md): Qt Linguist sources translations/*.ts,
# compiled by lrelease into the workbench's resources under :/i18n (app/gui/translations.hpp
# loads the one the desktop locale asks for). `cmake --build build --target posturelab_lupdate`
# runs lupdate over every source of the window (app/gui/, widgets/) and merges what is new into
# the .ts files: existing translations are kept, strings gone from the sources are kept as
# "vanished" (never dropped), and no line numbers are written, so that a moved string does not
# change the .ts and parallel branches merge.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)

# The .ts files, one per language: posturelab_<language>.ts.
set(POSTURELAB_TS_FILES ${PROJECT_SOURCE_DIR}/translations/posturelab_de.ts)

# posturelab_translations(<gui library> <qrc>): the lupdate target over the window's sources and
# the .qm files of every .ts built into <gui library> through the generated resource file <qrc>.
function(posturelab_translations gui_library qrc)
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/app/gui/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/*.hpp
       ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.hpp)
  list(SORT _sources)
  qt6_add_lupdate(posturelab NO_GLOBAL_TARGET TS_FILES ${POSTURELAB_TS_FILES} SOURCES ${_sources}
                  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
                  OPTIONS -locations none -no-ui-lines)
  qt6_add_lrelease(${gui_library} NO_GLOBAL_TARGET TS_FILES ${POSTURELAB_TS_FILES}
                   QM_FILES_OUTPUT_VARIABLE _qm_files OPTIONS -silent)
  set(_entries "")
  foreach(_qm ${_qm_files})
    get_filename_component(_name ${_qm} NAME)
    string(APPEND _entries "    <file alias=\"${_name}\">${_qm}</file>\n")
  endforeach()
  file(CONFIGURE OUTPUT ${qrc} CONTENT "<!DOCTYPE RCC>\n<RCC version=\"1.0\">\n  <qresource prefix=\"/i18n\">\n${_entries}  </qresource>\n</RCC>\n")
endfunction()
