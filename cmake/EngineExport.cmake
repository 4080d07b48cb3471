# SPDX-License-Identifier: GPL-3.0-or-later
# The engine as a CMake package. `cmake --install BUILD --prefix PREFIX` (or only its part:
# `--component Development`) installs the engine's static libraries, its public headers
# (engine/public_headers.cmake) under PREFIX/include/posturelab/ and PREFIX/lib/cmake/PostureLab/,
# so that another project does
#
#   find_package(PostureLab 0.1 REQUIRED)          # CMAKE_PREFIX_PATH=PREFIX
#   target_link_libraries(app PRIVATE posturelab::engine)
#
# and writes #include <posturelab/sim/simulation.hpp>.
#
# (or one folder's library, e.g. posturelab::kinematics). The Debian package posturelab-dev
# (cmake/Packaging.cmake) holds the Development component. tests/consumer is such a project; the ctest test
# engine_package_consumer installs this build and builds and runs it.
include(CMakePackageConfigHelpers)

set(POSTURELAB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/PostureLab)
get_property(_engine_libraries GLOBAL PROPERTY POSTURELAB_ENGINE_LIBRARIES)
install(TARGETS ${_engine_libraries} posturelab_engine EXPORT PostureLabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
include(${PROJECT_SOURCE_DIR}/engine/public_headers.cmake)
foreach(header IN LISTS POSTURELAB_PUBLIC_HEADERS)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/engine/${header} DESTINATION ${POSTURELAB_INSTALL_INCLUDEDIR}/${folder}
          COMPONENT Development)
endforeach()
install(EXPORT PostureLabTargets NAMESPACE posturelab:: DESTINATION ${POSTURELAB_INSTALL_CMAKEDIR}
        COMPONENT Development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/PostureLabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/PostureLabConfig.cmake
                              INSTALL_DESTINATION ${POSTURELAB_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the engine's API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/PostureLabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/PostureLabConfig.cmake
              ${PROJECT_BINARY_DIR}/PostureLabConfigVersion.cmake
        DESTINATION ${POSTURELAB_INSTALL_CMAKEDIR} COMPONENT Development)
