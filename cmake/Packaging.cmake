# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules and the Debian package (CPack). Included at the end of the top-level
# CMakeLists.txt, after the targets are defined. `cpack -G DEB` in the build tree writes
# posturelab_<version>_<arch>.deb; tests/packaging/test_deb_package.sh checks what it holds.
include(GNUInstallDirs)
# The package holds the Runtime component (CMAKE_INSTALL_DEFAULT_COMPONENT_NAME, top-level
# CMakeLists.txt); the engine's Development files (cmake/EngineExport.cmake) are not in it.

# Reverse-DNS id of the application: the desktop entry, the AppStream metainfo and the icon
# are all installed under this name.
set(POSTURELAB_APP_ID io.github.posturelab.PostureLab)
set(POSTURELAB_ICON_SIZES 16 22 24 32 48 64 128 256)
# Who answers for the package (Maintainer, changelog, copyright) and where the project lives.
# PostureLab has no public website or mailbox yet. Debian requires a Maintainer with an e-mail
# address, so the default one is on .invalid, the top-level domain reserved for addresses that
# can never be delivered (RFC 2606): it is truthful and does not pretend to reach anybody.
# Whoever distributes a build sets their own with -DPOSTURELAB_MAINTAINER="Name <address>".
# Without a homepage the package has no Homepage field, the copyright file no Source and the
# AppStream metainfo no homepage, bug tracker or screenshot URL (all three need a real site);
# -DPOSTURELAB_HOMEPAGE=https://… adds the Homepage field, Source and the metainfo's homepage.
set(POSTURELAB_MAINTAINER "PostureLab developers <maintainers@posturelab.invalid>" CACHE STRING
    "Maintainer of the Debian package: name <e-mail>")
set(POSTURELAB_HOMEPAGE "" CACHE STRING
    "Homepage of the project (package Homepage, copyright Source, AppStream homepage); empty: none")
if(POSTURELAB_HOMEPAGE AND NOT POSTURELAB_HOMEPAGE MATCHES "^https?://")
  message(FATAL_ERROR "POSTURELAB_HOMEPAGE must be an http(s) URL, not '${POSTURELAB_HOMEPAGE}'")
endif()
# Lines of the generated files that exist only with a homepage.
set(POSTURELAB_COPYRIGHT_SOURCE "")
set(POSTURELAB_METAINFO_URLS "")
if(POSTURELAB_HOMEPAGE)
  set(POSTURELAB_COPYRIGHT_SOURCE "\nSource: ${POSTURELAB_HOMEPAGE}")
  set(POSTURELAB_METAINFO_URLS "\n  <url type=\"homepage\">${POSTURELAB_HOMEPAGE}</url>")
endif()

install(TARGETS posturelab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# What posturelab-cli hands a command line with figures, or plan, to (app/cli/helper_hand_over.hpp).
if(TARGET posturelab-cli-full)
  install(TARGETS posturelab-cli-full RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/posturelab)
endif()
if(TARGET posturelab)
  install(TARGETS posturelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/posturelab/scenes
        FILES_MATCHING PATTERN "*.json")

# The scene file type (shared-mime-info): application/x-posturelab-scene, a JSON sub-class.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/${POSTURELAB_APP_ID}.mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${POSTURELAB_APP_ID}.xml)

# Debian's documentation of the package: the copyright file (DEP-5) and the changelog
# (Debian's format, gzip -9n: a native package's changelog.gz).
set(_doc ${CMAKE_INSTALL_DATADIR}/doc/posturelab)
configure_file(${PROJECT_SOURCE_DIR}/packaging/copyright.in ${PROJECT_BINARY_DIR}/packaging/copyright @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.in ${PROJECT_BINARY_DIR}/packaging/changelog @ONLY)
find_program(POSTURELAB_GZIP gzip REQUIRED)
find_program(POSTURELAB_HELP2MAN help2man DOC "help2man: the man pages from --help (packaging/install-deps.sh)")
set(_changelog ${PROJECT_BINARY_DIR}/packaging/changelog.gz)
add_custom_command(OUTPUT ${_changelog}
  COMMAND ${POSTURELAB_GZIP} -9nc ${PROJECT_BINARY_DIR}/packaging/changelog > ${_changelog}
  DEPENDS ${PROJECT_BINARY_DIR}/packaging/changelog VERBATIM)
set(_package_docs ${_changelog})

# Man pages posturelab-cli(1) and posturelab(1), written by help2man from the built programs'
# --help (CLI11, 80 columns; posturelab-cli's --help-all adds every command's options) and
# --version, and the bash and zsh completion scripts from their own CLI11 definitions.
set(_generated ${PROJECT_BINARY_DIR}/packaging)
set(_man_pages)
set(_completions)
function(posturelab_program_docs program target name)
  if(POSTURELAB_HELP2MAN)
    set(page ${_generated}/${program}.1)
    set(includes --include ${PROJECT_SOURCE_DIR}/packaging/${program}.h2m)
    set(depends ${target} ${PROJECT_SOURCE_DIR}/packaging/${program}.h2m)
    if(ARGN)  # a script that writes more sections from the built program
      set(extra ${_generated}/${program}-more.h2m)
      add_custom_command(OUTPUT ${extra} COMMAND ${ARGN} $<TARGET_FILE:${target}> > ${extra}
                         DEPENDS ${target} ${ARGN} VERBATIM)
      list(APPEND includes --include ${extra})
      list(APPEND depends ${extra})
    endif()
    add_custom_command(OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8
              ${POSTURELAB_HELP2MAN} --no-info --no-discard-stderr --section 1 --locale C.UTF-8
              --name ${name} --version-option --version ${includes}
              --output ${page} $<TARGET_FILE:${target}>
      COMMAND ${POSTURELAB_GZIP} -9nf ${page}
      DEPENDS ${depends} VERBATIM)
    set(_man_pages ${_man_pages} ${page}.gz PARENT_SCOPE)
  endif()
  add_custom_command(OUTPUT ${_generated}/${program}.bash ${_generated}/_${program}
    COMMAND $<TARGET_FILE:${target}> --completion bash > ${_generated}/${program}.bash
    COMMAND $<TARGET_FILE:${target}> --completion zsh > ${_generated}/_${program}
    DEPENDS ${target} VERBATIM)
  set(_completions ${_completions} ${_generated}/${program}.bash ${_generated}/_${program} PARENT_SCOPE)
  install(FILES ${_generated}/${program}.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ${program})
  install(FILES ${_generated}/_${program} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
endfunction()
posturelab_program_docs(posturelab-cli posturelab-cli
  "headless PostureLab: kinematics, runs, validation and planning"
  ${PROJECT_SOURCE_DIR}/packaging/man-commands.sh)
if(TARGET posturelab)
  posturelab_program_docs(posturelab posturelab
    "workbench for curve-constrained hyper-redundant manipulators")
endif()
add_custom_target(posturelab_package_docs ALL DEPENDS ${_package_docs} ${_man_pages} ${_completions})
install(FILES ${PROJECT_BINARY_DIR}/packaging/copyright ${_changelog} DESTINATION ${_doc})
if(_man_pages)
  install(FILES ${_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

install(FILES ${PROJECT_SOURCE_DIR}/packaging/posturelab.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
        RENAME ${POSTURELAB_APP_ID}.desktop)
configure_file(${PROJECT_SOURCE_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml.in
               ${PROJECT_BINARY_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml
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
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};Runtime;/")
set(CPACK_PACKAGE_NAME posturelab)
set(CPACK_PACKAGE_VENDOR "PostureLab developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "workbench for curve-constrained hyper-redundant manipulators")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${POSTURELAB_MAINTAINER}")
if(POSTURELAB_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${POSTURELAB_HOMEPAGE}")
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends is computed from the linked libraries by dpkg-shlibdeps (dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module (python/CMakeLists.txt) adds its interpreter and NumPy.
if(POSTURELAB_PYTHON_DEPENDS)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${POSTURELAB_PYTHON_DEPENDS}")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS hicolor-icon-theme)
# The synopsis (first line) is CPACK_PACKAGE_DESCRIPTION_SUMMARY, which CPack puts before
# this extended description; CPack indents its lines by one space (at most 80 columns then)
# and turns the empty line into " .".
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "PostureLab simulates planar arms of many links whose posture lies on a
serpenoid curve, so that three numbers fix every joint angle. The workbench
(posturelab) shows the arm following a posture-space path among obstacles
under feedforward, PD, open-loop or computed-torque control, with torques and
errors plotted live.

posturelab-cli runs scenes headless, solves kinematics, validates scene files,
runs parameter sweeps (sharded onto GNU parallel or Slurm) and exports the arm
as MJCF and URDF. The Python module posturelab offers the same engine with
NumPy arrays. Example scenes are in /usr/share/posturelab/scenes.")
include(CPack)
