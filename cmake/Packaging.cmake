# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules and the Debian package (CPack). Included at the end of the top-level
# CMakeLists.txt, after the targets are defined. `cpack -G DEB` in the build tree writes
# posturelab_<version>_<arch>.deb; tests/packaging/test_deb_package.sh checks what it holds.
include(GNUInstallDirs)

# Reverse-DNS id of the application: the desktop entry, the AppStream metainfo and the icon
# are all installed under this name.
set(POSTURELAB_APP_ID io.github.posturelab.PostureLab)
set(POSTURELAB_ICON_SIZES 16 22 24 32 48 64 128 256)

install(TARGETS posturelab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET posturelab)
  install(TARGETS posturelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/posturelab/scenes
        FILES_MATCHING PATTERN "*.json")

install(FILES ${PROJECT_SOURCE_DIR}/packaging/posturelab.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
        RENAME ${POSTURELAB_APP_ID}.desktop)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/posturelab.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${POSTURELAB_APP_ID}.svg)
foreach(size ${POSTURELAB_ICON_SIZES})
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/icons/${size}x${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME ${POSTURELAB_APP_ID}.png)
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME posturelab)
set(CPACK_PACKAGE_VENDOR "PostureLab developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "workbench for curve-constrained hyper-redundant manipulators")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "PostureLab developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends is computed from the linked libraries by dpkg-shlibdeps (dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module (python/CMakeLists.txt) adds its interpreter and NumPy.
if(POSTURELAB_PYTHON_DEPENDS)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${POSTURELAB_PYTHON_DEPENDS}")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS hicolor-icon-theme)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "${CPACK_PACKAGE_DESCRIPTION_SUMMARY}
 PostureLab simulates planar arms of many links whose posture lies on a serpenoid
 curve, so that three numbers fix every joint angle. The workbench (posturelab)
 shows the arm following a posture-space path among obstacles under feedforward,
 PD, open-loop or computed-torque control, with torques and errors plotted live.
 posturelab-cli runs scenes headless, solves kinematics, validates scene files,
 runs parameter sweeps (sharded onto GNU parallel or Slurm) and exports the arm
 as MJCF and URDF. The Python module posturelab (import posturelab) offers the
 same engine with NumPy arrays.
 Example scenes are in /usr/share/posturelab/scenes.")
include(CPack)
