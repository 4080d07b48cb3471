# SPDX-License-Identifier: GPL-3.0-or-later
# Reading and writing: scene JSON (with the file's extras), trace CSV, run summary JSON, tip
# path CSV, MJCF and URDF export.
posturelab_engine_library(io PUBLIC posturelab_sim nlohmann_json::nlohmann_json PRIVATE posturelab_world)
