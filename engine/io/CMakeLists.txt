# SPDX-License-Identifier: GPL-3.0-or-later
# Reading and writing: scene JSON (with the file's extras), trace CSV, run summary JSON, tip
# path CSV, MJCF and URDF export, the interactive replay page.
posturelab_engine_library(io PUBLIC posturelab_sim nlohmann_json::nlohmann_json PRIVATE posturelab_world)
# The replay page's template, script and style (resources/report/) built into the library
# (cmake/EmbedText.cmake): engine/io/replay_resources.hpp.
set(_report ${PROJECT_SOURCE_DIR}/resources/report)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/replay_resources_embedded.cpp)
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_embedded} -DHEADER=engine/io/replay_resources.hpp -DNAMESPACE=posturelab
          "-DENTRIES=replayPageTemplate=${_report}/replay.html|replayScript=${_report}/replay.js|replayStyle=${_report}/replay.css"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${_report}/replay.html ${_report}/replay.js ${_report}/replay.css ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the replay page (resources/report/)" VERBATIM)
target_sources(posturelab_io PRIVATE ${_embedded})
