# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian package: built with CPack from this build tree, unpacked and checked.
# Needs the build to be complete (cpack installs the built binaries); CI runs ctest after it.
add_test(NAME packaging_deb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_deb_package.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
          $<IF:$<AND:$<BOOL:${POSTURELAB_HARDENING}>,$<NOT:$<BOOL:${POSTURELAB_ANY_SANITIZER}>>>,fortified,plain>)
set_tests_properties(packaging_deb PROPERTIES TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     RUN_SERIAL ON)
