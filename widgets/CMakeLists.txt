# SPDX-License-Identifier: GPL-3.0-or-later
# Qt Widgets and QCustomPlot views: they show engine data and emit intents, never own the scene.
file(GLOB POSTURELAB_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(posturelab_widgets STATIC ${POSTURELAB_WIDGETS_SOURCES})
target_include_directories(posturelab_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(posturelab_widgets
  PUBLIC posturelab_engine Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6
  PRIVATE posturelab_warnings)
