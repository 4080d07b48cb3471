# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian packages: built with CPack from this build tree, unpacked and checked.
# Needs the build to be complete (cpack installs the built binaries); CI runs ctest after it.
add_test(NAME packaging_deb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_deb_package.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
          $<IF:$<AND:$<BOOL:${POSTURELAB_HARDENING}>,$<NOT:$<BOOL:${POSTURELAB_ANY_SANITIZER}>>>,fortified,plain>)
# RESOURCE_LOCK (not RUN_SERIAL): the two package tests each run cpack on this build tree, so
# they take turns; the rest of the suite runs beside them. COST: started first, as long tests.
set_tests_properties(packaging_deb PROPERTIES TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     RESOURCE_LOCK posturelab_cpack COST 50)
# Each package installed into a fresh minimal Debian 12 root with its declared Depends only
# (debootstrap, apt-get from Debian's archive; root), its commands run there. The first run
# makes the base root and downloads ≈ 250 MB of Debian packages into
# fresh-root-cache/ (≈ 10 min on a slow line); later runs reuse both (≈ 3 min). Label package:
# `ctest -L package` runs both package tests; the default workflow (CI) runs it with the rest.
add_test(NAME packaging_deb_install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_deb_install.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${CMAKE_CURRENT_BINARY_DIR}/fresh-root-cache)
set_tests_properties(packaging_deb PROPERTIES LABELS package)
set_tests_properties(packaging_deb_install PROPERTIES LABELS package TIMEOUT 1800
                     RESOURCE_LOCK posturelab_cpack COST 300)
