# SPDX-License-Identifier: GPL-3.0-or-later
# Help ▸ User guide shows the documentation of the source tree as it is: README.md, LICENSE and
# every docs/*.md and docs/*.png, built into the workbench's resources under the paths they
# have here (qrc:/README.md, qrc:/docs/workbench.md), so that the relative links between them
# work in the guide as they do in the tree (app/gui/user_guide_browser.hpp). A page added to
# docs/ is picked up at the next build; the file is rewritten only when the list changes.
function(posturelab_user_guide_resources qrc)
  file(GLOB _pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/*.png)
  list(SORT _pages)
  set(_entries "")
  foreach(_file ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE ${_pages})
    file(RELATIVE_PATH _alias ${PROJECT_SOURCE_DIR} ${_file})
    string(APPEND _entries "    <file alias=\"${_alias}\">${_file}</file>\n")
  endforeach()
  file(CONFIGURE OUTPUT ${qrc} CONTENT "<!DOCTYPE RCC>\n<RCC version=\"1.0\">\n  <qresource prefix=\"/\">\n${_entries}  </qresource>\n</RCC>\n")
endfunction()
