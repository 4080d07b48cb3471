# SPDX-License-Identifier: GPL-3.0-or-later
# posturelab-cli: the headless front (kinematics, runs, validation, planning), without Qt or
# OMPL: a command line with figures (`run --plots`, `stability --plots`) or `plan` is handed
# to the helper posturelab-cli-full, the same commands with the workbench's plot widgets
# (drawing on the offscreen platform) and the planner (app/cli/helper_hand_over.hpp). Without
# the GUI libraries (POSTURELAB_BUILD_GUI=OFF) there is no helper and --plots says so.
file(GLOB POSTURELAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER POSTURELAB_CLI_SOURCES EXCLUDE REGEX
     ".*/(cli_main|helper_hand_over|helper_hand_over_in_process|plan_search|plan_search_by_helper)\\.cpp$")
# What posturelab-cli has instead of the helper's plotting and planning, and what the others have.
set(POSTURELAB_CLI_HAND_OVER ${CMAKE_CURRENT_SOURCE_DIR}/cli/helper_hand_over.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_search_by_helper.cpp)
set(POSTURELAB_CLI_IN_PROCESS ${CMAKE_CURRENT_SOURCE_DIR}/cli/helper_hand_over_in_process.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_search.cpp)
# Each figure file X.cpp has a stand-in X_without_gui.cpp that refuses plots; every other CLI
# source is the same in every build and never sees Qt. run_plot_options.cpp (the plot options
# as --help shows them) is Qt-free too: posturelab-cli defines them to hand them over.
set(POSTURELAB_CLI_STAND_IN_SOURCES ${POSTURELAB_CLI_SOURCES})
list(FILTER POSTURELAB_CLI_STAND_IN_SOURCES INCLUDE REGEX ".*_without_gui\\.cpp$")
string(REGEX REPLACE "_without_gui\\.cpp" ".cpp" POSTURELAB_CLI_PLOT_SOURCES "${POSTURELAB_CLI_STAND_IN_SOURCES}")
list(REMOVE_ITEM POSTURELAB_CLI_SOURCES ${POSTURELAB_CLI_STAND_IN_SOURCES} ${POSTURELAB_CLI_PLOT_SOURCES})
set(POSTURELAB_CLI_OPTIONS ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_plot_options.cpp)
set(POSTURELAB_CLI_REFUSALS ${POSTURELAB_CLI_STAND_IN_SOURCES})
list(FILTER POSTURELAB_CLI_REFUSALS EXCLUDE REGEX ".*/run_plot_options_without_gui\\.cpp$")
# posturelab_cli_core: the commands, compiled once without any Qt (no Qt include path: a Qt or
# widgets header there fails every build), linked into every CLI program.
add_library(posturelab_cli_core OBJECT ${POSTURELAB_CLI_SOURCES})
target_include_directories(posturelab_cli_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(posturelab_cli_core PUBLIC posturelab_engine CLI11::CLI11 PRIVATE posturelab_warnings)
target_compile_definitions(posturelab_cli_core PRIVATE POSTURELAB_VERSION="${PROJECT_VERSION}")
# No QObject in the CLI: no moc step.
set_target_properties(posturelab_cli_core PROPERTIES AUTOMOC OFF)
# posturelab_cli_lib: the commands drawing in process (the helper, the workbench's help layout,
# the tests' runCli), or refusing to in a build without the GUI libraries.
if(POSTURELAB_BUILD_GUI)
  add_library(posturelab_cli_lib STATIC ${POSTURELAB_CLI_PLOT_SOURCES} ${POSTURELAB_CLI_IN_PROCESS})
  # render_video.cpp draws with the workbench's export code (app/gui/export/run_video.hpp): a
  # cycle of two static libraries, which CMake links as such.
  target_link_libraries(posturelab_cli_lib PRIVATE posturelab_widgets posturelab_gui_lib)
else()
  add_library(posturelab_cli_lib STATIC ${POSTURELAB_CLI_STAND_IN_SOURCES} ${POSTURELAB_CLI_IN_PROCESS})
endif()
target_link_libraries(posturelab_cli_lib PUBLIC posturelab_cli_core PRIVATE posturelab_warnings)
set_target_properties(posturelab_cli_lib PROPERTIES AUTOMOC OFF)
if(POSTURELAB_BUILD_GUI)
  # The helper: installed in libexec; posturelab-cli finds it beside itself or there.
  include(GNUInstallDirs)
  add_executable(posturelab-cli-full cli/cli_main.cpp)
  target_link_libraries(posturelab-cli-full PRIVATE posturelab_cli_lib posturelab_warnings)
  set_target_properties(posturelab-cli-full PROPERTIES AUTOMOC OFF)
  file(RELATIVE_PATH _helper_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR}/posturelab)
  add_executable(posturelab-cli cli/cli_main.cpp ${POSTURELAB_CLI_OPTIONS} ${POSTURELAB_CLI_REFUSALS}
                 ${POSTURELAB_CLI_HAND_OVER})
  target_link_libraries(posturelab-cli PRIVATE posturelab_cli_core posturelab_warnings)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/helper_hand_over.cpp PROPERTIES
    COMPILE_DEFINITIONS POSTURELAB_HELPER_RELATIVE_DIR="${_helper_dir}")
  # Building (or testing) posturelab-cli builds what it hands figures and plans to.
  add_dependencies(posturelab-cli posturelab-cli-full)
else()
  add_executable(posturelab-cli cli/cli_main.cpp)
  target_link_libraries(posturelab-cli PRIVATE posturelab_cli_lib posturelab_warnings)
endif()
set_target_properties(posturelab-cli PROPERTIES AUTOMOC OFF)
# The CLI as POSTURELAB_BUILD_GUI=OFF builds it (the same command objects, the plot stand-ins,
# no Qt), for the test build_without_gui: it costs a few small sources and a link instead of a
# second build of the engine.
if(POSTURELAB_BUILD_GUI AND POSTURELAB_BUILD_TESTS)
  add_executable(posturelab-cli-without-gui cli/cli_main.cpp ${POSTURELAB_CLI_STAND_IN_SOURCES}
                 ${POSTURELAB_CLI_IN_PROCESS})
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
  # Videos (app/gui/export/video_writer.cpp): Debian's FFmpeg libraries (libx264, libvpx inside);
  # GLOBAL: the video tests probe what was written with libavformat.
  pkg_check_modules(POSTURELAB_FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale libavutil)
  target_link_libraries(posturelab_gui_lib PUBLIC posturelab_widgets PkgConfig::POSTURELAB_GIFLIB
                        PRIVATE posturelab_cli_lib PkgConfig::POSTURELAB_IMAGEQUANT PkgConfig::POSTURELAB_FFMPEG
                        posturelab_warnings Qt6::Test)  # Qt6::Test: --monkey's events (app/gui/monkey)
  # The window in the desktop's language: translations/*.ts built in (cmake/Translations.cmake).
  include(${PROJECT_SOURCE_DIR}/cmake/Translations.cmake)
  posturelab_translations(posturelab_gui_lib ${CMAKE_CURRENT_BINARY_DIR}/i18n/translations.qrc)
  target_sources(posturelab_gui_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/i18n/translations.qrc)
  add_executable(posturelab gui/gui_main.cpp)
  target_link_libraries(posturelab PRIVATE posturelab_gui_lib posturelab_warnings)
endif()
