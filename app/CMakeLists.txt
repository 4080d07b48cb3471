# SPDX-License-Identifier: GPL-3.0-or-later
# posturelab-cli: the headless front (kinematics, runs, validation, planning). Qt only for
# `run --plots`, which draws the workbench's plot widgets on the offscreen platform; without
# the GUI libraries (POSTURELAB_BUILD_GUI=OFF) the CLI has no Qt and --plots says so.
file(GLOB POSTURELAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER POSTURELAB_CLI_SOURCES EXCLUDE REGEX ".*/cli_main\\.cpp$")
# Each figure file X.cpp has a stand-in X_without_gui.cpp that refuses plots; every other CLI
# source is the same in both builds and never sees Qt.
set(POSTURELAB_CLI_STAND_IN_SOURCES ${POSTURELAB_CLI_SOURCES})
list(FILTER POSTURELAB_CLI_STAND_IN_SOURCES INCLUDE REGEX ".*_without_gui\\.cpp$")
string(REGEX REPLACE "_without_gui\\.cpp" ".cpp" POSTURELAB_CLI_PLOT_SOURCES "${POSTURELAB_CLI_STAND_IN_SOURCES}")
list(REMOVE_ITEM POSTURELAB_CLI_SOURCES ${POSTURELAB_CLI_STAND_IN_SOURCES} ${POSTURELAB_CLI_PLOT_SOURCES})
# posturelab_cli_core: the commands, compiled once without any Qt (no Qt include path: a Qt or
# widgets header there fails every build), linked into posturelab_cli_lib and, in a GUI build
# with tests, into posturelab-cli-without-gui too (tests/cli/check_build_without_gui.cmake).
add_library(posturelab_cli_core OBJECT ${POSTURELAB_CLI_SOURCES})
target_include_directories(posturelab_cli_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(posturelab_cli_core PUBLIC posturelab_engine CLI11::CLI11 PRIVATE posturelab_warnings)
target_compile_definitions(posturelab_cli_core PRIVATE POSTURELAB_VERSION="${PROJECT_VERSION}")
# No QObject in the CLI: no moc step.
set_target_properties(posturelab_cli_core PROPERTIES AUTOMOC OFF)
if(POSTURELAB_BUILD_GUI)
  add_library(posturelab_cli_lib STATIC ${POSTURELAB_CLI_PLOT_SOURCES})
  target_link_libraries(posturelab_cli_lib PRIVATE posturelab_widgets)
else()
  add_library(posturelab_cli_lib STATIC ${POSTURELAB_CLI_STAND_IN_SOURCES})
endif()
target_link_libraries(posturelab_cli_lib PUBLIC posturelab_cli_core PRIVATE posturelab_warnings)
set_target_properties(posturelab_cli_lib PROPERTIES AUTOMOC OFF)
add_executable(posturelab-cli cli/cli_main.cpp)
target_link_libraries(posturelab-cli PRIVATE posturelab_cli_lib posturelab_warnings)
set_target_properties(posturelab-cli PROPERTIES AUTOMOC OFF)
# The CLI as POSTURELAB_BUILD_GUI=OFF builds it (the same command objects, the plot stand-ins,
# no Qt), for the test build_without_gui: it costs two small sources and a link instead of a
# second build of the engine.
if(POSTURELAB_BUILD_GUI AND POSTURELAB_BUILD_TESTS)
  add_executable(posturelab-cli-without-gui cli/cli_main.cpp ${POSTURELAB_CLI_STAND_IN_SOURCES})
  target_link_libraries(posturelab-cli-without-gui PRIVATE posturelab_cli_core posturelab_warnings)
  set_target_properties(posturelab-cli-without-gui PROPERTIES AUTOMOC OFF)
endif()

if(POSTURELAB_BUILD_GUI)
  # posturelab: the workbench. Everything but main() lives in a library the GUI tests link.
  file(GLOB_RECURSE POSTURELAB_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  list(FILTER POSTURELAB_GUI_SOURCES EXCLUDE REGEX ".*/gui_main\\.cpp$")
  # Help ▸ User guide: the documentation files as resources (cmake/UserGuideResources.cmake).
  include(${PROJECT_SOURCE_DIR}/cmake/UserGuideResources.cmake)
  posturelab_user_guide_resources(${CMAKE_CURRENT_BINARY_DIR}/help/user_guide.qrc)
  add_library(posturelab_gui_lib STATIC ${POSTURELAB_GUI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/posturelab.qrc
              ${CMAKE_CURRENT_BINARY_DIR}/help/user_guide.qrc)
  target_include_directories(posturelab_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(posturelab_gui_lib PUBLIC
    POSTURELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes" POSTURELAB_VERSION="${PROJECT_VERSION}")
  target_compile_definitions(posturelab_gui_lib PRIVATE  # Help ▸ About lists them
    POSTURELAB_BOX2D_VERSION="${box2d_VERSION}" POSTURELAB_OMPL_VERSION="${ompl_VERSION}")
  # posturelab_cli_lib: the help layout (app/cli/help_formatter) shared by both programs.
  # Animated GIFs (app/gui/gif_writer.cpp): giflib and libimagequant, both with pkg-config files.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(POSTURELAB_GIFLIB REQUIRED IMPORTED_TARGET libgif)
  pkg_check_modules(POSTURELAB_IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
  target_link_libraries(posturelab_gui_lib PUBLIC posturelab_widgets PkgConfig::POSTURELAB_GIFLIB
                        PRIVATE posturelab_cli_lib PkgConfig::POSTURELAB_IMAGEQUANT posturelab_warnings)
  add_executable(posturelab gui/gui_main.cpp)
  target_link_libraries(posturelab PRIVATE posturelab_gui_lib posturelab_warnings)
endif()
