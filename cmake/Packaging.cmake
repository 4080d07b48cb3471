# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules and the Debian packages (CPack). Included at the end of the top-level
# CMakeLists.txt, after the targets are defined. `cpack -G DEB` in the build tree writes one
# .deb per install component, split the way Debian splits a program with a library:
#   component    package              what it holds
#   cli          posturelab-cli       posturelab-cli (no Qt), its man page and completion, the scenes
#   workbench    posturelab           the workbench, the helper posturelab-cli-full (Qt: --plots,
#                                     plan), desktop entry, metainfo, icons, the scene MIME type
#   python       python3-posturelab   the Python module (python/CMakeLists.txt)
#   Development  posturelab-dev       the engine's headers, static libraries and CMake package
#                                     (cmake/EngineExport.cmake) and its API documentation
# each named <package>_<version>_<arch>.deb, each with its copyright and changelog in
# /usr/share/doc/<package>. tests/packaging/test_deb_package.sh checks what they hold,
# test_deb_install.sh installs each into a fresh Debian 12 root.
include(GNUInstallDirs)
set(POSTURELAB_PACKAGE_COMPONENTS cli workbench python Development)
set(POSTURELAB_PACKAGE_cli posturelab-cli)
set(POSTURELAB_PACKAGE_workbench posturelab)
set(POSTURELAB_PACKAGE_python python3-posturelab)
set(POSTURELAB_PACKAGE_Development posturelab-dev)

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

install(TARGETS posturelab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
# What posturelab-cli hands a command line with figures, or plan, to (app/cli/helper_hand_over.hpp):
# in the workbench's package, which links Qt anyway.
if(TARGET posturelab-cli-full)
  install(TARGETS posturelab-cli-full RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/posturelab
          COMPONENT workbench)
endif()
if(TARGET posturelab)
  install(TARGETS posturelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT workbench)
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/posturelab/scenes
        COMPONENT cli FILES_MATCHING PATTERN "*.json")

# The scene file type (shared-mime-info): application/x-posturelab-scene, a JSON sub-class,
# which the desktop entry opens.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/${POSTURELAB_APP_ID}.mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${POSTURELAB_APP_ID}.xml COMPONENT workbench)

# Debian's documentation of each package: the copyright file (DEP-5) and the changelog
# (Debian's format, gzip -9n: a native package's changelog.gz) in /usr/share/doc/<package>.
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
function(posturelab_program_docs program target component name)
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
    # help2man copies the programs' UTF-8 (λ, …, ≥) into the page; man-ascii.sh turns every
    # non-ASCII character into troff's \[uXXXX], which troff reads in any locale.
    add_custom_command(OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8
              ${POSTURELAB_HELP2MAN} --no-info --no-discard-stderr --section 1 --locale C.UTF-8
              --name ${name} --version-option --version ${includes}
              --output ${page}.utf8 $<TARGET_FILE:${target}>
      COMMAND ${PROJECT_SOURCE_DIR}/packaging/man-ascii.sh ${page}.utf8 ${page}
      COMMAND ${POSTURELAB_GZIP} -9nf ${page}
      DEPENDS ${depends} ${PROJECT_SOURCE_DIR}/packaging/man-ascii.sh VERBATIM)
    set(_man_pages ${_man_pages} ${page}.gz PARENT_SCOPE)
    install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT ${component})
  endif()
  add_custom_command(OUTPUT ${_generated}/${program}.bash ${_generated}/_${program}
    COMMAND $<TARGET_FILE:${target}> --completion bash > ${_generated}/${program}.bash
    COMMAND $<TARGET_FILE:${target}> --completion zsh > ${_generated}/_${program}
    DEPENDS ${target} VERBATIM)
  set(_completions ${_completions} ${_generated}/${program}.bash ${_generated}/_${program} PARENT_SCOPE)
  install(FILES ${_generated}/${program}.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ${program} COMPONENT ${component})
  install(FILES ${_generated}/_${program} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions
          COMPONENT ${component})
endfunction()
posturelab_program_docs(posturelab-cli posturelab-cli cli
  "headless PostureLab: kinematics, runs, validation and planning"
  ${PROJECT_SOURCE_DIR}/packaging/man-commands.sh)
if(TARGET posturelab)
  posturelab_program_docs(posturelab posturelab workbench
    "workbench for curve-constrained hyper-redundant manipulators")
endif()
add_custom_target(posturelab_package_docs ALL DEPENDS ${_package_docs} ${_man_pages} ${_completions})
foreach(component IN LISTS POSTURELAB_PACKAGE_COMPONENTS)
  install(FILES ${PROJECT_BINARY_DIR}/packaging/copyright ${_changelog}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${POSTURELAB_PACKAGE_${component}} COMPONENT ${component})
endforeach()

install(FILES ${PROJECT_SOURCE_DIR}/packaging/posturelab.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
        RENAME ${POSTURELAB_APP_ID}.desktop COMPONENT workbench)
configure_file(${PROJECT_SOURCE_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml.in
               ${PROJECT_BINARY_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/packaging/${POSTURELAB_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT workbench)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/posturelab.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${POSTURELAB_APP_ID}.svg COMPONENT workbench)
foreach(size ${POSTURELAB_ICON_SIZES})
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/icons/${size}x${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME ${POSTURELAB_APP_ID}.png COMPONENT workbench)
endforeach()


# Every install rule names one of the packages' components: a rule without one (the top-level
# CMakeLists.txt's CMAKE_INSTALL_DEFAULT_COMPONENT_NAME) would be in no package.
get_cmake_property(_install_components COMPONENTS)
foreach(component IN LISTS _install_components)
  if(NOT component IN_LIST POSTURELAB_PACKAGE_COMPONENTS)
    message(FATAL_ERROR "install component '${component}' is in no Debian package: give the rule "
                        "COMPONENT with one of ${POSTURELAB_PACKAGE_COMPONENTS} (cmake/Packaging.cmake)")
  endif()
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL ${POSTURELAB_PACKAGE_COMPONENTS})
set(CPACK_PACKAGE_NAME posturelab)
set(CPACK_PACKAGE_VENDOR "PostureLab developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# Each CPACK_DEBIAN_<COMPONENT>_DESCRIPTION has its own synopsis (its first line). CPackDeb puts
# CPACK_PACKAGE_DESCRIPTION_SUMMARY before every package's description unless it is CPack's
# default ("<project> built using CMake", CPack.cmake), which it would otherwise take from the
# project's DESCRIPTION: so the default, spelled out.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${POSTURELAB_MAINTAINER}")
if(POSTURELAB_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${POSTURELAB_HOMEPAGE}")
endif()
# The binary packages come from one source package, posturelab (the changelog's name).
set(CPACK_DEBIAN_PACKAGE_SOURCE posturelab)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends is computed from the linked libraries by dpkg-shlibdeps (dpkg-dev), and each
# package adds what it needs besides. "(= version)": packages of one build go together.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(_same_version "(= ${PROJECT_VERSION})")
foreach(component IN LISTS POSTURELAB_PACKAGE_COMPONENTS)
  string(TOUPPER ${component} _upper)
  set(CPACK_DEBIAN_${_upper}_PACKAGE_NAME ${POSTURELAB_PACKAGE_${component}})
endforeach()
# The common paragraph of every description (CPack indents its lines by one space: at most 80
# columns then, and turns an empty line into " .").
set(_about "PostureLab simulates planar arms of many links whose posture lies on a
serpenoid curve, so that three numbers fix every joint angle, under
feedforward, PD, open-loop or computed-torque control.")

# posturelab-cli: no Qt, no OpenGL (its Depends are its own libraries: libc, libstdc++, Box2D).
# GNU parallel and Slurm run sharded sweeps (docs/sweeps.md); the workbench's package has the
# helper for figures (--plots) and plan, which posturelab-cli names when it is missing.
set(CPACK_DEBIAN_CLI_PACKAGE_SUGGESTS "parallel, slurm-wlm, posturelab ${_same_version}")
set(CPACK_DEBIAN_CLI_DESCRIPTION "headless PostureLab: kinematics, runs, sweeps and model export
${_about}

posturelab-cli runs scenes headless, solves kinematics, validates scene files,
runs parameter sweeps (sharded onto GNU parallel or Slurm) and exports the arm
as MJCF and URDF. Example scenes are in /usr/share/posturelab/scenes. Figures
(run --plots) and plan need the package posturelab.")

# posturelab: the workbench and posturelab-cli-full (Qt, QCustomPlot, OMPL, FFmpeg).
set(CPACK_DEBIAN_WORKBENCH_PACKAGE_DEPENDS "posturelab-cli ${_same_version}")
set(CPACK_DEBIAN_WORKBENCH_PACKAGE_RECOMMENDS hicolor-icon-theme)
set(CPACK_DEBIAN_WORKBENCH_DESCRIPTION "workbench for curve-constrained hyper-redundant manipulators
${_about}

The workbench (posturelab) shows the arm following a posture-space path among
obstacles, with torques and errors plotted live. This package also holds what
posturelab-cli hands figures (run --plots) and path planning (plan) to.")

# python3-posturelab: the module built for one interpreter ABI (python/CMakeLists.txt: that
# python3 and NumPy, the arrays it returns).
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
if(POSTURELAB_PYTHON_DEPENDS)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${POSTURELAB_PYTHON_DEPENDS}")
endif()
set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-matplotlib, python3-pandas, python3-distributed")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "PostureLab's engine for Python 3, with NumPy arrays
${_about}

The module posturelab loads scenes, runs them, solves kinematics and sweeps
parameters (on a concurrent.futures executor or Dask) with the numbers of
posturelab-cli; it has type stubs (PEP 561).")

# posturelab-dev: static libraries, so no shlibdeps; what its CMake package finds
# (cmake/PostureLabConfig.cmake.in) and the libraries its targets link (OMPL and the Boost
# libraries by path, ODE through OMPL).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libeigen3-dev, nlohmann-json3-dev, libbox2d-dev, libompl-dev, libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "PostureLab's engine for C++: headers, static libraries, CMake package
${_about}

find_package(PostureLab) and posturelab::engine give a C++20 program the
engine of the workbench (headers in /usr/include/posturelab). The API
documentation is in /usr/share/doc/posturelab-dev/api.")
include(CPack)
